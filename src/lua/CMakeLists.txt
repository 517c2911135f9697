hoplab_layer(lua
  SOURCES spec.cpp args.cpp binding.cpp help_text.cpp callback.cpp context.cpp runtime.cpp
          safe_loading.cpp sandbox.cpp interrupt_hook.cpp values.cpp
          column_docs.cpp run_result.cpp basics_binding.cpp
          trace_binding.cpp leg_binding.cpp terrain_arg.cpp model_binding.cpp slip_binding.cpp
          slipic_binding.cpp terrain_binding.cpp deadbeat_binding.cpp run_commands.cpp
          legsim_binding.cpp range_binding.cpp study_call.cpp value_identity.cpp function_code.cpp
          sweep_binding.cpp
          map_binding.cpp periodic_scan_binding.cpp viability_binding.cpp plot_binding.cpp
          animate_binding.cpp fit_binding.cpp stable_speed_binding.cpp trace_lock.cpp
          api_reference.cpp step_events.cpp
  DEPS hoplab_core hoplab_engine hoplab_model hoplab_leg hoplab_slip hoplab_slipic hoplab_plan hoplab_sim
       hoplab_analysis hoplab_fit hoplab_view PkgConfig::LUA)
