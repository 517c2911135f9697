hoplab_layer(slip
  SOURCES slip_params.cpp flight.cpp stance_odeint.cpp stance_cvode.cpp hybrid_step.cpp
          slip_model.cpp
  DEPS hoplab_model hoplab_core SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
       SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared Boost::headers)
