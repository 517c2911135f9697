hoplab_layer(view
  SOURCES plot_style.cpp plot_script.cpp plot_render.cpp progress_bar.cpp
  DEPS hoplab_core)
