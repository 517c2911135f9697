hoplab_layer(plan
  SOURCES commands.cpp deadbeat.cpp infeasibility_report.cpp plan_horizon.cpp plan_search.cpp terrain_knowledge.cpp
  DEPS hoplab_model hoplab_core Boost::headers)
