#include "server/http/router.h"


namespace curio::server {
namespace {

std::vector<std::string> split_path(std::string_view path) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < path.size()) {
    while (i < path.size() && path[i] == '/') ++i;
    const std::size_t j = path.find('/', i);
    const std::size_t end = j == std::string_view::npos ? path.size() : j;
    if (end > i) out.emplace_back(path.substr(i, end - i));
    i = end;
  }
  return out;
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

std::string url_decode(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '%' && i + 2 < text.size()) {
      const int hi = hex_value(text[i + 1]), lo = hex_value(text[i + 2]);
      if (hi >= 0 && lo >= 0) {
        out.push_back(static_cast<char>(hi * 16 + lo));
        i += 2;
        continue;
      }
    }
    out.push_back(text[i] == '+' ? ' ' : text[i]);
  }
  return out;
}

std::pair<std::string, std::map<std::string, std::string>> split_target(std::string_view target) {
  const std::size_t q = target.find('?');
  std::map<std::string, std::string> query;
  if (q != std::string_view::npos) {
    std::string_view rest = target.substr(q + 1);
    while (!rest.empty()) {
      const std::size_t amp = rest.find('&');
      const std::string_view pair = rest.substr(0, amp);
      const std::size_t eq = pair.find('=');
      if (!pair.empty())
        query[url_decode(pair.substr(0, eq))] = eq == std::string_view::npos ? "" : url_decode(pair.substr(eq + 1));
      if (amp == std::string_view::npos) break;
      rest = rest.substr(amp + 1);
    }
  }
  return {url_decode(target.substr(0, q)), query};
}

std::int64_t path_id(const RouteMatch& match, const std::string& what) {
  const std::string& text = match.params.at("id");
  try {
    std::size_t used = 0;
    const long long id = std::stoll(text, &used);
    if (used == text.size() && id > 0) return id;
  } catch (const std::exception&) {
  }
  throw HttpProblem{http::status::not_found, "Unknown " + what,
                    "'" + text + "' is not a " + what + " id: ids are positive integers"};
}

void Router::add(http::verb method, const std::string& pattern, Handler handler, std::size_t max_body) {
  routes_.push_back({method, split_path(pattern), std::move(handler), max_body});
}

const Router::Route* Router::find(http::verb method, std::string_view path, RouteMatch* match, bool* path_known) const {
  const auto segments = split_path(path);
  *path_known = false;
  for (const Route& r : routes_) {
    if (r.segments.size() != segments.size()) continue;
    RouteMatch m;
    bool ok = true;
    for (std::size_t i = 0; i < segments.size() && ok; ++i) {
      const std::string& p = r.segments[i];
      if (p.size() > 2 && p.front() == '{' && p.back() == '}') m.params[p.substr(1, p.size() - 2)] = segments[i];
      else ok = p == segments[i];
    }
    if (!ok) continue;
    *path_known = true;
    if (r.method != method) continue;
    if (match) *match = std::move(m);
    return &r;
  }
  return nullptr;
}

std::size_t Router::body_limit(http::verb method, std::string_view target) const {
  bool known = false;
  const Route* r = find(method, split_target(target).first, nullptr, &known);
  return r ? r->max_body : 0;
}

Response Router::handle(const Request& request) const {
  auto [path, query] = split_target(request.target());
  RouteMatch match;
  bool known = false;
  const Route* r = find(request.method(), path, &match, &known);
  if (!r) {
    if (known)
      return problem_response(http::status::method_not_allowed, "Method not allowed",
                              std::string(request.method_string()) + " is not supported on " + path +
                                  ": see /api/openapi.yaml for the methods each path takes",
                              request.version());
    return problem_response(http::status::not_found, "Not found",
                            "no endpoint at " + path + ": see /api/openapi.yaml for the API", request.version());
  }
  match.query = std::move(query);
  try {
    Response response = r->handler(request, match);
    response.version(request.version());
    response.keep_alive(request.keep_alive());
    return response;
  } catch (const HttpProblem& p) {
    Response response = problem_response(p.status, p.title, p.detail, request.version());
    response.keep_alive(request.keep_alive());
    return response;
  } catch (const std::exception& e) {
    return problem_response(http::status::internal_server_error, "Internal error",
                            std::string("the server failed handling this request: ") + e.what(), request.version());
  }
}

}  // namespace curio::server
