// The leg fit's table as text and as CSV with a JSON sidecar (leg_fit.hpp).
#include <cmath>
#include <cstdio>

#include "hoplab/core/atomic_file.hpp"
#include "hoplab/core/csv_format.hpp"
#include "hoplab/core/version.hpp"
#include "hoplab/fit/leg_fit.hpp"

namespace hoplab {
namespace {

// Angles are shown in degrees.
double shown(const std::string& unit, double value) {
  return unit == "rad" ? value * 180 / M_PI : value;
}
std::string shown_unit(const std::string& unit) {
  return unit == "rad" ? "deg" : unit;
}

std::string number(double value, int precision = 4) {
  if (std::isnan(value)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", precision, value);
  return text;
}

std::string padded(const std::string& text, std::size_t width) {
  return text.size() >= width ? text + " " : text + std::string(width - text.size(), ' ');
}

std::string target_line(const LegFitRow& row) {
  const LegTarget& t = row.target;
  const std::string unit = shown_unit(t.unit);
  std::string paper = std::string(t.sense == TargetSense::equal ? "" : target_sense_name(t.sense)) +
                      number(shown(t.unit, t.paper)) + " +- " + number(shown(t.unit, t.tolerance));
  std::string line = padded(t.name, 22) + padded(paper + (unit.empty() ? "" : " " + unit), 24) +
                     padded(number(shown(t.unit, row.start.value)), 10) +
                     padded(number(shown(t.unit, row.fitted.value)), 10) +
                     padded(number(row.residual, 3), 9) + (row.met ? "yes" : "NOT MET");
  if (!row.fitted.note.empty()) line += "  (" + row.fitted.note + ")";
  return line + "\n";
}

std::string parameter_line(const LegFitParameter& p) {
  const LegCoordinate& c = p.coordinate;
  return padded(c.name, 22) + padded(number(p.start), 10) + padded(number(p.fitted), 10) + "[" +
         number(c.lower) + ", " + number(c.upper) + "]" + (c.unit.empty() ? "" : " " + c.unit) +
         (p.at_bound ? "  at a bound" : "") + "\n";
}

std::string leg_line(const LegParams& leg) {
  char text[400];
  std::snprintf(text, sizeof text,
                "fitted leg (%s knee): body %.4g kg; thigh %.4g kg, %.4g m, com %.4g m, inertia "
                "%.4g kg m^2; shank %.4g kg, %.4g m, com %.4g m, inertia %.4g kg m^2\n",
                knee_name(leg.knee), leg.body_mass, leg.thigh.mass, leg.thigh.length, leg.thigh.com,
                leg.thigh.inertia, leg.shank.mass, leg.shank.length, leg.shank.com,
                leg.shank.inertia);
  return text;
}

void write_text(std::FILE* out, const std::string& text) {
  const std::string field = csv_field(text);
  std::fwrite(field.data(), 1, field.size(), out);
}

const std::vector<std::string>& csv_columns() {
  static const std::vector<std::string> columns = {"target", "figure",   "quantity",  "unit",
                                                   "sense",  "paper",    "tolerance", "start",
                                                   "fitted", "residual", "met",       "note"};
  return columns;
}

void write_rows(const LegFitResult& result, std::FILE* out) {
  for (std::size_t c = 0; c < csv_columns().size(); ++c)
    std::fprintf(out, c ? ",%s" : "%s", csv_columns()[c].c_str());
  std::fputc('\n', out);
  for (const LegFitRow& row : result.rows) {
    const LegTarget& t = row.target;
    for (const std::string& s : {t.name, t.figure, t.quantity, t.unit})
      write_text(out, s), std::fputc(',', out);
    write_text(out, target_sense_name(t.sense));
    for (double v : {t.paper, t.tolerance, row.start.value, row.fitted.value, row.residual})
      std::fputc(',', out), write_csv_number(out, v);
    std::fprintf(out, ",%d,", row.met ? 1 : 0);
    write_text(out, row.fitted.note);
    std::fputc('\n', out);
  }
}

nlohmann::json sidecar(const LegFitResult& result, const CsvProvenance& provenance,
                       const nlohmann::json& metadata) {
  nlohmann::json j = metadata.is_object() ? metadata : nlohmann::json::object();
  nlohmann::json parameters = nlohmann::json::array();
  for (const LegFitParameter& p : result.parameters)
    parameters.push_back({{"name", p.coordinate.name},
                          {"unit", p.coordinate.unit},
                          {"start", p.start},
                          {"fitted", p.fitted},
                          {"lower", p.coordinate.lower},
                          {"upper", p.coordinate.upper},
                          {"at_bound", p.at_bound}});
  j["leg"] = to_json(result.leg);
  j["free"] = parameters;
  j["cost"] = result.fit.cost;
  j["start_cost"] = result.fit.start_cost;
  j["evaluations"] = result.fit.evaluations;
  j["stop_reason"] = result.fit.stop_reason;
  j["seconds"] = result.seconds;
  j["hoplab_version"] = kVersion;
  j["command"] = provenance.command;
  j["rows"] = result.rows.size();
  nlohmann::json columns = nlohmann::json::array();
  for (const std::string& c : csv_columns())
    columns.push_back({{"name", c},
                       {"unit", c == "paper" || c == "tolerance" || c == "start" || c == "fitted"
                                    ? "the row's unit"
                                    : ""}});
  j["columns"] = columns;
  return j;
}

}  // namespace

std::string leg_fit_table(const LegFitResult& result) {
  std::string text = padded("target", 22) + padded("paper", 24) + padded("start", 10) +
                     padded("fitted", 10) + padded("residual", 9) + "met\n";
  int met = 0;
  for (const LegFitRow& row : result.rows) {
    text += target_line(row);
    met += row.met ? 1 : 0;
  }
  text += "\n" + padded("free", 22) + padded("start", 10) + padded("fitted", 10) + "bounds\n";
  for (const LegFitParameter& p : result.parameters) text += parameter_line(p);
  text += "\n" + leg_line(result.leg);
  char tail[300];
  std::snprintf(tail, sizeof tail,
                "cost %.4g (start %.4g), %d of %zu targets met, %d evaluations in %.1f s (%s)\n",
                result.fit.cost, result.fit.start_cost, met, result.rows.size(),
                result.fit.evaluations, result.seconds, result.fit.stop_reason.c_str());
  return text + tail;
}

void write_leg_fit_csv(const LegFitResult& result, const std::string& path,
                       const CsvProvenance& provenance, const nlohmann::json& metadata) {
  const std::string json = sidecar(result, provenance, metadata)
                               .dump(2, ' ', false, nlohmann::json::error_handler_t::replace) +
                           "\n";
  write_files_atomically({
      {path, [&](std::FILE* out) { write_rows(result, out); }},
      {path + ".json", [&](std::FILE* out) { std::fwrite(json.data(), 1, json.size(), out); }},
  });
}

}  // namespace hoplab
