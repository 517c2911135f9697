#pragma once
// The JSON the HTML viewer's script reads (viewer.js): a run's frames as flat coordinate arrays,
// its hops, ground, plots and colours. Numbers are written with the decimals display needs
// (times to 1 us, positions to 10 um, plot values to 4 significant digits); NaN is null.
#include <string>
#include <vector>

#include "hoplab/view/animation.hpp"
#include "hoplab/view/run_scene.hpp"

namespace hoplab::detail {

std::string run_json(const RunScene& scene, const AnimationOptions& options);

// JSON text pieces: a string (escaped, with "</" written as "<\/" so it cannot end a <script>),
// and number lists with fixed decimals or significant digits.
std::string json_string(const std::string& text);
std::string json_fixed(const std::vector<double>& values, int decimals);
std::string json_significant(const std::vector<double>& values, int digits);

// The page: <!DOCTYPE html> with the style, the data in a <script type="application/json"
// id="hoplab-data"> and the viewer's script inline.
std::string viewer_page(const std::string& title, const std::string& data_json);

}  // namespace hoplab::detail
