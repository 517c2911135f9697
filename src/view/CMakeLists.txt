# The viewer's script and style become string literals in a generated source.
set(viewer_assets ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp)
add_custom_command(
  OUTPUT ${viewer_assets}
  COMMAND ${CMAKE_COMMAND} -DOUT=${viewer_assets} -DJS=${CMAKE_CURRENT_SOURCE_DIR}/viewer.js
          -DCSS=${CMAKE_CURRENT_SOURCE_DIR}/viewer.css -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS viewer.js viewer.css embed_assets.cmake
  COMMENT "Embedding the HTML viewer's script")

hoplab_layer(view
  SOURCES plot_style.cpp image_cells.cpp plot_script.cpp plot_render.cpp progress_bar.cpp
          run_scene.cpp scene_ground.cpp scene_plots.cpp scene_layout.cpp terrain_profile.cpp
          svg_animation.cpp scene_json.cpp html_viewer.cpp gif_animation.cpp subprocess.cpp
          animation_file.cpp map_viewer.cpp ${viewer_assets}
  DEPS hoplab_core hoplab_leg)
target_include_directories(hoplab_view PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
