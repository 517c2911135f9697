hoplab_layer(slip
  SOURCES step_model.cpp slip_params.cpp flight.cpp stance_odeint.cpp stance_cvode.cpp
          hybrid_step.cpp slip_model.cpp trajectory.cpp apex_map.cpp fixed_points.cpp periodic.cpp
          basin.cpp stability_map.cpp
  DEPS hoplab_core SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
       SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared Boost::headers
       Threads::Threads)
