#include "server/http/router.h"

#include <atomic>
#include <future>
#include <system_error>

#include "server/errors/service_error.h"
#include "server/http/url.h"
#include "server/log/logger.h"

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

std::string names_of(const std::set<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

}  // namespace

std::int64_t path_id(const RouteMatch& match, const std::string& what) {
  const std::string& text = match.params.at("id");
  if (!text.empty() && text.size() <= 18 && text.find_first_not_of("0123456789") == std::string::npos) {
    const long long id = std::stoll(text);
    if (id > 0) return id;
  }
  throw HttpProblem{http::status::not_found, "Unknown " + what,
                    "'" + text + "' is not a " + what + " id: ids are positive integers"};
}

void Router::add(http::verb method, const std::string& pattern, Handler handler, RouteOptions options) {
  add_async(
      method, pattern,
      [handler = std::move(handler)](const Request& req, const RouteMatch& m, Reply reply) {
        reply(handler(req, m));
      },
      std::move(options));
}

void Router::add_async(http::verb method, const std::string& pattern, AsyncHandler handler, RouteOptions options) {
  routes_.push_back({method, split_path(pattern), std::move(handler), std::move(options)});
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

const RouteOptions* Router::options(http::verb method, std::string_view target) const {
  bool known = false;
  const Route* r = find(method, split_target(target).path, nullptr, &known);
  return r ? &r->options : nullptr;
}

namespace {

// The cause goes to the log, not to the client: library messages can carry
// paths and internals, and say nothing a client could act on.
Response internal_problem(const std::string& cause, unsigned version) {
  static std::atomic<std::uint64_t> incidents{0};
  const std::uint64_t n = ++incidents;
  log_error("http", "incident " + std::to_string(n) + ": " + cause);
  return problem_response(http::status::internal_server_error, "Internal error",
                          "the server failed answering this request (incident " + std::to_string(n) +
                              " in its log); try again, and report it if it persists",
                          version);
}

Response service_problem(const ServiceError& e, unsigned version) {
  using Kind = ServiceError::Kind;
  http::status status = http::status::internal_server_error;
  switch (e.kind()) {
    case Kind::kBadRequest: status = http::status::bad_request; break;
    case Kind::kInvalid: status = http::status::unprocessable_entity; break;
    case Kind::kNotFound: status = http::status::not_found; break;
    case Kind::kConflict: status = http::status::conflict; break;
    case Kind::kBusy: status = http::status::service_unavailable; break;
    case Kind::kUnsupportedMedia: status = http::status::unsupported_media_type; break;
    case Kind::kTooLarge: status = http::status::payload_too_large; break;
    case Kind::kStorageFull:
    case Kind::kStoredLimit: status = http::status::insufficient_storage; break;
    case Kind::kUnavailable: status = http::status::service_unavailable; break;
    case Kind::kInternal: break;
  }
  if (e.kind() == Kind::kStorageFull || e.kind() == Kind::kUnavailable) log_error("store", e.what());
  Response r = problem_response(status, e.title(), e.what(), version, e.field());
  if (e.kind() == Kind::kBusy) r.set(http::field::retry_after, "5");
  return r;
}

}  // namespace

Response problem_for_current_exception(unsigned version) {
  try {
    throw;
  } catch (const HttpProblem& p) {
    return problem_response(p.status, p.title, p.detail, version);
  } catch (const ServiceError& e) {
    if (e.kind() != ServiceError::Kind::kInternal) return service_problem(e, version);
    return internal_problem(e.what(), version);
  } catch (const std::system_error& e) {
    // A file the server writes: a full disk or a read-only folder is the operator's to fix, and the client's to know.
    if (e.code() == std::errc::no_space_on_device || e.code() == std::errc::file_too_large) {
      log_error("store", e.what());
      return problem_response(http::status::insufficient_storage, "Server disk full",
                              "the server's disk has no room for this (" + e.code().message() + "): try again later",
                              version);
    }
    if (e.code() == std::errc::read_only_file_system || e.code() == std::errc::permission_denied) {
      log_error("store", e.what());
      return problem_response(http::status::service_unavailable, "Store unavailable",
                              "the server cannot write its data folder (" + e.code().message() + ")", version);
    }
    return internal_problem(e.what(), version);
  } catch (const std::exception& e) {
    return internal_problem(e.what(), version);
  } catch (...) {
    log_error("http", "a handler threw a non-standard exception");
    return problem_response(http::status::internal_server_error, "Internal error",
                            "the server failed answering this request", version);
  }
}

void reply_with(const Reply& reply, unsigned version, const std::function<Response()>& make) {
  Response response;
  try {
    response = make();
  } catch (...) {
    response = problem_for_current_exception(version);
  }
  reply(std::move(response));
}

void Router::dispatch(const Request& request, std::shared_ptr<UploadBody> upload, Reply reply) const {
  const unsigned version = request.version();
  const bool keep_alive = request.keep_alive();
  // Once only, even if a handler replies and then throws.
  auto replied = std::make_shared<std::atomic<bool>>(false);
  Reply finish = [reply = std::move(reply), version, keep_alive, replied](Response response) {
    if (replied->exchange(true)) return;
    response.version(version);
    response.keep_alive(keep_alive);
    reply(std::move(response));
  };
  std::string problem;
  auto target = parse_target(request.target(), problem);
  if (!target) return finish(problem_response(http::status::bad_request, "Bad request target", problem, version));
  RouteMatch match;
  bool known = false;
  const Route* r = find(request.method(), target->path, &match, &known);
  if (!r) {
    if (known)
      return finish(problem_response(http::status::method_not_allowed, "Method not allowed",
                                     std::string(request.method_string()) + " is not supported on " + target->path +
                                         ": see /api/openapi.yaml for the methods each path takes",
                                     version));
    return finish(problem_response(http::status::not_found, "Not found",
                                   "no endpoint at " + target->path + ": see /api/openapi.yaml for the API", version));
  }
  for (const auto& [name, value] : target->query)
    if (!r->options.query.contains(name))
      return finish(problem_response(
          http::status::bad_request, "Unknown query parameter",
          "'" + name + "' is not a query parameter of " + target->path + " (accepted: " + names_of(r->options.query) +
              ")" + (name == "token" ? "; send the access token as 'Authorization: Bearer <token>'" : ""),
          version));
  match.query = std::move(target->query);
  if (r->options.upload) match.upload = upload ? std::move(upload) : memory_upload(request.body());
  try {
    r->handler(request, match, finish);
  } catch (...) {
    finish(problem_for_current_exception(version));
  }
}

Response Router::handle(const Request& request) const {
  auto promise = std::make_shared<std::promise<Response>>();
  auto future = promise->get_future();
  dispatch(request, nullptr, [promise](Response r) { promise->set_value(std::move(r)); });
  return future.get();
}

}  // namespace curio::server
