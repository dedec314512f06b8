// Request routing by method and path pattern ("/api/maps/{id}/image"), kept
// free of sockets so handlers are tested directly.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "server/http/response.h"

namespace curio::server {

struct RouteMatch {
  std::map<std::string, std::string> params;  // {name} segments
  std::map<std::string, std::string> query;   // decoded ?a=b&c=d
};

using Handler = std::function<Response(const Request&, const RouteMatch&)>;

class Router {
 public:
  // max_body: the largest request body this route accepts (bytes).
  void add(http::verb method, const std::string& pattern, Handler handler, std::size_t max_body = 64 * 1024);

  // The body limit for a request line, so large uploads are allowed only where
  // they belong; 0 if no route matches.
  std::size_t body_limit(http::verb method, std::string_view target) const;

  // Answers a request: the matched handler's response, 404 or 405 problems
  // otherwise, and a 500 problem if a handler throws something unexpected.
  Response handle(const Request& request) const;

 private:
  struct Route {
    http::verb method;
    std::vector<std::string> segments;
    Handler handler;
    std::size_t max_body;
  };
  const Route* find(http::verb method, std::string_view path, RouteMatch* match, bool* path_known) const;
  std::vector<Route> routes_;
};

// The positive integer in the route's {id} segment; throws a 404 HttpProblem
// naming `what` ("map", "session") otherwise.
std::int64_t path_id(const RouteMatch& match, const std::string& what);

// Splits "/a/b?x=1" into its path and decoded query; percent-decoding included.
std::string url_decode(std::string_view text);
std::pair<std::string, std::map<std::string, std::string>> split_target(std::string_view target);

}  // namespace curio::server
