hoplab_layer(slip
  SOURCES spring_law.cpp slip_params.cpp flight.cpp stance_odeint.cpp stance_cvode.cpp hybrid_step.cpp
          hybrid_model.cpp slip_model.cpp
  DEPS hoplab_model hoplab_core SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
       SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared Boost::headers)
