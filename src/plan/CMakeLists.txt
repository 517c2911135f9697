hoplab_layer(plan
  SOURCES polyline_terrain.cpp random_terrain.cpp terrain_csv.cpp commands.cpp deadbeat.cpp
          sweep.cpp
  DEPS hoplab_slip Boost::headers)
