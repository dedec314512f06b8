#include "server/api/session_routes.h"

#include <algorithm>
#include <fstream>

#include "json/parameters_json.h"
#include "server/api/json_body.h"
#include "server/errors/service_error.h"
#include "server/wire/session_json.h"
#include "server/wire/zip_archive.h"

namespace curio::server {
namespace {

std::int64_t session_id(const RouteMatch& m) { return path_id(m, "session"); }

int cell_index(const RouteMatch& m, const std::string& name) {
  const std::string& text = m.params.at(name);
  if (!text.empty() && text.size() <= 6 && text.find_first_not_of("0123456789") == std::string::npos)
    return std::stoi(text);
  throw ServiceError(ServiceError::Kind::kNotFound, "No such cell", "'" + text + "' is not a cell " + name + ": use an integer");
}

// {"period_ms": n}, the one setting a running session can change, checked against its declaration.
std::chrono::milliseconds period_of(const Request& req) {
  const nlohmann::json body = json_body(req, "session change", "{\"period_ms\": n}");
  if (!body.is_object() || body.size() != 1 || !body.contains("period_ms"))
    throw ServiceError(ServiceError::Kind::kInvalid, "Invalid session change",
                       "send {\"period_ms\": n}: the step period is the only setting a session can change");
  const params::Table table("session change", {*session_parameters().find("period_ms")});
  try {
    return std::chrono::milliseconds(table.resolve(json::raw_value(body)).integer("period_ms"));
  } catch (const params::ParamError& e) {
    throw ServiceError(ServiceError::Kind::kInvalid, "Invalid session change", e.what(), e.field());
  }
}

ServiceError bad_query(const std::string& name, const std::string& detail) {
  return ServiceError(ServiceError::Kind::kBadRequest, "Invalid query parameter", detail, name);
}

std::int64_t positive_integer(const std::string& name, const std::string& text) {
  if (text.empty() || text.size() > 15 || text.find_first_not_of("0123456789") != std::string::npos ||
      std::stoll(text) < 1)
    throw bad_query(name, "'" + name + "' must be a positive integer, got '" + text + "'");
  return std::stoll(text);
}

std::string names_of(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

constexpr std::size_t kMaxPage = 1000;

// ?map_id=&state=&planner=&experiment=&limit=&cursor=&include=last_step, each checked by name.
SessionFilter filter_of(const RouteMatch& m) {
  SessionFilter f;
  const auto given = [&m](const char* name) -> const std::string* {
    const auto it = m.query.find(name);
    return it == m.query.end() ? nullptr : &it->second;
  };
  if (const auto* v = given("map_id")) f.map_id = positive_integer("map_id", *v);
  if (const auto* v = given("experiment")) f.experiment = positive_integer("experiment", *v);
  if (const auto* v = given("state")) {
    f.state = parse_session_state(*v);
    std::vector<std::string> names;
    for (const SessionState st : all_session_states()) names.push_back(to_string(st));
    if (!f.state) throw bad_query("state", "'" + *v + "' is not a session state: use " + names_of(names));
  }
  if (const auto* v = given("planner")) {
    const auto& choices = session_parameters().find("planner")->choices;
    if (std::find(choices.begin(), choices.end(), *v) == choices.end())
      throw bad_query("planner", "'" + *v + "' is not a planner: use " + names_of(choices));
    f.planner = *v;
  }
  if (const auto* v = given("limit")) {
    const std::int64_t limit = positive_integer("limit", *v);
    if (limit > static_cast<std::int64_t>(kMaxPage))
      throw bad_query("limit", "'limit' is at most " + std::to_string(kMaxPage) + ", got " + *v);
    f.limit = static_cast<std::size_t>(limit);
  }
  if (const auto* v = given("cursor")) f.after = positive_integer("cursor", *v);
  if (const auto* v = given("include")) {
    if (*v != "last_step") throw bad_query("include", "'include' takes last_step (each session's last step), got '" + *v + "'");
    f.with_last_step = true;
  }
  return f;
}

// The same listing's next page: the request's own filters, the new cursor.
std::string next_page(const RouteMatch& m, std::int64_t after) {
  std::string url = "/api/sessions?";
  for (const auto& [name, value] : m.query)
    if (name != "cursor") url += name + "=" + value + "&";  // values are checked names and integers: nothing to escape
  return url + "cursor=" + std::to_string(after);
}

}  // namespace

void add_session_routes(Router& router, SessionService& sessions) {
  router.add(http::verb::post, "/api/sessions", [&sessions](const Request& req, const RouteMatch&) {
    const SessionInfo info = sessions.create(parse_session_request(raw_body(req, "session parameters")));
    Response r = json_response(http::status::created, session_json(info));
    r.set(http::field::location, "/api/sessions/" + std::to_string(info.id));
    return r;
  });
  RouteOptions listing;
  listing.query = {"map_id", "state", "planner", "experiment", "limit", "cursor", "include"};
  router.add(
      http::verb::get, "/api/sessions",
      [&sessions](const Request&, const RouteMatch& m) {
        const SessionFilter filter = filter_of(m);
        const SessionPage page = sessions.page(filter);
        nlohmann::json list = nlohmann::json::array();
        for (const SessionInfo& i : page.sessions) list.push_back(session_json(i, filter.with_last_step));
        const bool more = page.next_after.has_value();
        return json_response(http::status::ok,
                             {{"sessions", list},
                              {"next_cursor", more ? nlohmann::json(std::to_string(*page.next_after)) : nlohmann::json()},
                              {"next", more ? nlohmann::json(next_page(m, *page.next_after)) : nlohmann::json()}});
      },
      listing);
  router.add(http::verb::get, "/api/sessions/{id}", [&sessions](const Request&, const RouteMatch& m) {
    return json_response(http::status::ok, session_json(sessions.info(session_id(m))));
  });
  router.add(http::verb::patch, "/api/sessions/{id}", [&sessions](const Request& req, const RouteMatch& m) {
    const std::int64_t id = session_id(m);
    sessions.info(id);  // an unknown session is a 404 before its body is judged
    return json_response(http::status::ok, session_json(sessions.set_period(id, period_of(req))));
  });
  router.add(http::verb::get, "/api/sessions/{id}/cells/{col}/{row}", [&sessions](const Request&, const RouteMatch& m) {
    return json_response(http::status::ok,
                         cell_json(sessions.cell(session_id(m), cell_index(m, "col"), cell_index(m, "row"))));
  });
  router.add(http::verb::post, "/api/sessions/{id}/{action}", [&sessions](const Request&, const RouteMatch& m) {
    const std::int64_t id = session_id(m);
    const std::string& name = m.params.at("action");
    const auto action = parse_session_action(name);
    if (!action) {
      std::string names;
      for (const auto& t : session_transitions())
        if (names.find(to_string(t.action)) == std::string::npos) names += (names.empty() ? "" : ", ") + to_string(t.action);
      sessions.info(id);  // unknown sessions first
      throw ServiceError(ServiceError::Kind::kNotFound, "Unknown action",
                         "'" + name + "' is not a session action: use " + names);
    }
    return json_response(http::status::accepted, session_json(sessions.control(id, *action)));
  });
  router.add(http::verb::get, "/api/sessions/{id}/results/{file}", [&sessions](const Request&, const RouteMatch& m) {
    const std::int64_t id = session_id(m);
    const std::string& file = m.params.at("file");
    return file_download(sessions.results_file(id, file), "session-" + std::to_string(id) + "-" + file);
  });
  router.add(http::verb::get, "/api/sessions/{id}/results.zip", [&sessions](const Request&, const RouteMatch& m) {
    const std::int64_t id = session_id(m);
    const std::string folder = "session-" + std::to_string(id);
    return download_response(zip_archive(sessions.results_files(id), folder), "application/zip", folder + "-results.zip");
  });
  router.add_async(http::verb::delete_, "/api/sessions/{id}", [&sessions](const Request& req, const RouteMatch& m, Reply reply) {
    // Answered once the session's files and record are gone (after any step or results in progress).
    sessions.remove(session_id(m), [reply = std::move(reply), version = req.version()] {
      reply(Response{http::status::no_content, version});
    });
  });
  router.add(http::verb::get, "/api/maps/{id}/comparison", [&sessions](const Request&, const RouteMatch& m) {
    const std::int64_t map = path_id(m, "map");
    sessions.require_map(map);
    nlohmann::json rows = nlohmann::json::array();
    for (const SessionInfo& i : sessions.list(map)) {
      nlohmann::json row = session_json(i, /*with_last_step=*/false);
      if (i.results_ready) {
        std::ifstream in(sessions.results_file(i.id, "summary.json"));
        const auto summary = nlohmann::json::parse(in, nullptr, false);
        if (!summary.is_discarded()) {
          row["vs_truth"] = summary.value("vs_truth", nlohmann::json());
          row["vs_batch"] = summary.value("vs_batch", nlohmann::json());
          row["batch_vs_truth"] = summary.value("batch_vs_truth", nlohmann::json());
        }
      }
      rows.push_back(std::move(row));
    }
    return json_response(http::status::ok, {{"map_id", map}, {"sessions", rows}});
  });
}

}  // namespace curio::server
