hoplab_layer(analysis
  SOURCES apex_map.cpp fixed_points.cpp periodic.cpp basin.cpp stability_map.cpp sweep.cpp
  DEPS hoplab_model hoplab_core Boost::headers Threads::Threads)
