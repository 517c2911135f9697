// The self-contained HTML viewer of one run: the page (scene_json.hpp) with the run's data.
#include "hoplab/view/animation.hpp"
#include "scene_json.hpp"

namespace hoplab {

std::string html_viewer(const RunScene& scene, const AnimationOptions& options) {
  validate(options);
  return detail::viewer_page(scene.title,
                             "{\"kind\":\"run\",\"run\":" + detail::run_json(scene, options) + "}");
}

}  // namespace hoplab
