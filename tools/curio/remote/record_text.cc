#include "tools/curio/remote/record_text.h"

#include <cmath>
#include <cstdio>

#include "tools/curio/remote/json_fields.h"

namespace curio::cli::remote {
namespace {

using nlohmann::json;

// Appends `piece` to `out`, after `separator` unless `out` is empty. (Also
// keeps GCC 12's -Wrestrict false positive on `"," + std::string` away.)
void append(std::string& out, const char* separator, const std::string& piece) {
  if (!out.empty()) out.append(separator);
  out.append(piece);
}

std::string list_text(const json& list, const char* separator = ", ") {
  if (!list.is_array() || list.empty()) return "-";
  std::string out;
  for (const auto& v : list) append(out, separator, cell_text(v));
  return out;
}

std::string actions_note(const json& record) {
  const json& actions = member(record, "actions");
  return actions.is_array() && !actions.empty() ? " (actions: " + list_text(actions) + ")" : "";
}

std::string duration_text(double seconds) {
  char text[32];
  if (seconds < 90) std::snprintf(text, sizeof text, "%.0f s", seconds);
  else if (seconds < 5400) std::snprintf(text, sizeof text, "%.0f min", seconds / 60);
  else std::snprintf(text, sizeof text, "%.1f h", seconds / 3600);
  return text;
}

// A run parameter as it was set: numbers in their shortest exact form (alpha=0.1, not 0.100).
std::string parameter_text(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array()) {
    std::string out;
    for (const auto& item : v) append(out, ",", item.dump());
    return out;
  }
  return v.dump();
}

std::string parameters_text(const json& parameters) {
  std::string out;
  for (const auto& [name, v] : parameters.items()) {
    if (v.is_object()) {
      for (const auto& [inner, w] : v.items()) append(out, " ", inner + "=" + parameter_text(w));
    } else {
      append(out, " ", name + "=" + parameter_text(v));
    }
  }
  return out;
}

std::string steps_text(const json& session) {
  return cell_text(member(session, "steps_done")) + "/" + cell_text(member(member(session, "params"), "steps"));
}

std::string jobs_text(const json& experiment) {
  const json& p = member(experiment, "progress");
  return cell_text(member(p, "jobs_done")) + "/" + cell_text(member(p, "jobs_total"));
}

std::string size_text(const json& map) { return cell_text(member(map, "width")) + "x" + cell_text(member(map, "height")); }

std::string maps_of(const json& experiment) {
  const json& maps = member(experiment, "maps");
  if (!maps.is_array() || maps.empty()) return list_text(member(experiment, "map_ids"));
  std::string out;
  for (const auto& m : maps) append(out, ", ", cell_text(member(m, "id")) + " " + cell_text(member(m, "name")));
  return out;
}

}  // namespace

std::string cell_text(const json& v, int digits) {
  if (v.is_null()) return "-";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (!std::isfinite(d)) return "-";
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", digits, d);
    return text;
  }
  return v.dump();
}

std::string health_text(const json& h) {
  std::string out = "curio-server " + cell_text(member(h, "version")) + " is " + cell_text(member(h, "status")) + ": API " +
                    cell_text(member(h, "api_version")) + ", kernel " + cell_text(member(h, "kernel")) + ", " +
                    cell_text(member(h, "maps")) + " maps";
  if (member(h, "sessions_restored") == false) out += " (still restoring stored sessions)";
  return out + "\n";
}

std::string map_line(const json& m) {
  std::string line = "map " + cell_text(member(m, "id")) + " '" + cell_text(member(m, "name")) + "': " + size_text(m) + " " +
                     cell_text(member(m, "format")) + ", " + cell_text(member(m, "status"));
  const std::string status = cell_text(member(m, "status"));
  if (status == "extracting" && member(m, "progress").is_number()) {
    line += " (" + std::to_string(static_cast<int>(100 * member(m, "progress").get<double>())) + "%)";
  } else if (status == "ready") {
    line += ", " + cell_text(member(m, "words")) + " words";
  } else if (status == "failed" && member(m, "error").is_string()) {
    line += ": " + cell_text(member(m, "error"));
  }
  return line + (member(m, "has_labels") == true ? ", with labels" : ", no labels");
}

std::string map_text(const json& m) {
  std::string out = map_line(m) + "\n";
  out += "  created " + cell_text(member(m, "created_at")) + ", " + cell_text(member(m, "file_bytes")) + " bytes\n";
  const json& words = member(m, "words_summary");
  if (words.is_object()) {
    out += "  grid: " + cell_text(member(words, "cells")) + " cells of " + cell_text(member(words, "cell_px")) +
           " px; vocabulary " + cell_text(member(words, "vocabulary")) + "\n";
    for (const auto& [name, e] : words.items())
      if (e.is_object()) out += "  " + name + ": " + cell_text(member(e, "words")) + " words in " + cell_text(member(e, "seconds"), 1) + " s\n";
  }
  return out;
}

Table maps_table(const json& maps) {
  Table t{{"id", "name", "size", "format", "status", "words", "labels", "created"}, {}};
  for (const auto& m : maps)
    t.rows.push_back({cell_text(member(m, "id")), cell_text(member(m, "name")), size_text(m), cell_text(member(m, "format")),
                      cell_text(member(m, "status")), cell_text(member(m, "words")), cell_text(member(m, "has_labels")),
                      cell_text(member(m, "created_at"))});
  return t;
}

std::string session_line(const json& s) {
  const json& p = member(s, "params");
  std::string line = "session " + cell_text(member(s, "id")) + " on map " + cell_text(member(s, "map_id")) + ": " +
                     cell_text(member(s, "state")) + ", " + steps_text(s) + " steps, " + cell_text(member(p, "planner")) +
                     ", seed " + cell_text(member(p, "seed"));
  if (member(s, "results_ready") == true) line += ", results ready";
  if (const json& e = member(s, "error"); e.is_string() && !e.get<std::string>().empty()) line += "; error: " + e.get<std::string>();
  if (const json& e = member(s, "results_error"); e.is_string()) line += "; no results: " + e.get<std::string>();
  return line + actions_note(s);
}

std::string session_text(const json& s) {
  std::string out = session_line(s) + "\n";
  out += "  created " + cell_text(member(s, "created_at")) + ", started " + cell_text(member(s, "started_at")) + ", finished " +
         cell_text(member(s, "finished_at")) + "\n";
  out += "  late steps " + cell_text(member(s, "late_steps")) + ", cells of " + cell_text(member(s, "cell_px")) + " px, " +
         (member(s, "has_truth") == true ? "scored against the map's labels" : "no labels to score against") + "\n";
  return out + "  parameters: " + parameters_text(member(s, "params")) + "\n";
}

Table sessions_table(const json& sessions) {
  Table t{{"id", "map", "state", "steps", "planner", "seed", "results", "created"}, {}};
  for (const auto& s : sessions)
    t.rows.push_back({cell_text(member(s, "id")), cell_text(member(s, "map_id")), cell_text(member(s, "state")), steps_text(s),
                      cell_text(member(member(s, "params"), "planner")), cell_text(member(member(s, "params"), "seed")),
                      cell_text(member(s, "results_ready")), cell_text(member(s, "created_at"))});
  return t;
}

std::string experiment_line(const json& e) {
  std::string line = "experiment " + cell_text(member(e, "id")) + ": " + cell_text(member(e, "state")) + ", " + jobs_text(e) + " jobs";
  if (const json& eta = member(e, "eta_s"); eta.is_number()) line += ", about " + duration_text(eta.get<double>()) + " left";
  if (member(e, "results_ready") == true) line += ", results ready";
  if (const json& err = member(e, "error"); err.is_string() && !err.get<std::string>().empty()) line += "; error: " + err.get<std::string>();
  return line + actions_note(e);
}

std::string experiment_text(const json& e) {
  std::string out = experiment_line(e) + "\n";
  out += "  maps: " + maps_of(e) + "\n";
  out += "  planners: " + list_text(member(e, "planners")) + "\n";
  out += "  lengths: " + list_text(member(e, "lengths")) + "; restarts " + cell_text(member(e, "restarts")) + ", seed " +
         cell_text(member(e, "seed")) + "\n";
  out += "  created " + cell_text(member(e, "created_at")) + ", started " + cell_text(member(e, "started_at")) + ", finished " +
         cell_text(member(e, "finished_at")) + "\n";
  return out + "  parameters: " + parameters_text(member(e, "parameters")) + "\n";
}

Table experiments_table(const json& experiments) {
  Table t{{"id", "state", "jobs", "maps", "planners", "lengths", "restarts", "created"}, {}};
  for (const auto& e : experiments)
    t.rows.push_back({cell_text(member(e, "id")), cell_text(member(e, "state")), jobs_text(e), maps_of(e),
                      std::to_string(member(e, "planners").size()), list_text(member(e, "lengths"), ","),
                      cell_text(member(e, "restarts")), cell_text(member(e, "created_at"))});
  return t;
}

}  // namespace curio::cli::remote
