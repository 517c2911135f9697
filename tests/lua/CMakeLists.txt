hoplab_gtest(lua_test
  SOURCES runtime_test.cpp binding_test.cpp leg_binding_test.cpp slip_binding_test.cpp
          slipic_binding_test.cpp quantity_rules_test.cpp planner_binding_test.cpp
          legsim_binding_test.cpp
          sweep_binding_test.cpp hardening_test.cpp api_contract_test.cpp
          animate_binding_test.cpp fit_binding_test.cpp map_binding_test.cpp
          viability_binding_test.cpp callback_mutation_test.cpp
          study_identity_test.cpp input_edges_test.cpp mistakes_test.cpp terrain_kinds_test.cpp
  DEPS hoplab_lua)
# White-box tests of the binding layer read its private headers (help_text.hpp).
target_include_directories(lua_test PRIVATE ${PROJECT_SOURCE_DIR}/src/lua)
