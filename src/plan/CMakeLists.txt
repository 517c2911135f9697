hoplab_layer(plan
  SOURCES polyline_terrain.cpp random_terrain.cpp terrain_csv.cpp commands.cpp deadbeat.cpp plan_search.cpp
  DEPS hoplab_model hoplab_core Boost::headers)
