#include "server/api/map_routes.h"

#include <boost/asio/post.hpp>
#include <fstream>

#include "server/errors/service_error.h"
#include "server/wire/map_json.h"

namespace curio::server {
namespace {

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::int64_t map_id(const RouteMatch& m) { return path_id(m, "map"); }

bool with_sessions_of(const RouteMatch& m) {
  const auto it = m.query.find("with_sessions");
  if (it == m.query.end() || it->second == "false") return false;
  if (it->second == "true") return true;
  throw ServiceError(ServiceError::Kind::kBadRequest, "Invalid query parameter",
                     "'with_sessions' is true or false, got '" + it->second + "'", "with_sessions");
}

}  // namespace

void add_map_routes(Router& router, MapCatalog& maps, boost::asio::thread_pool& workers, SessionService& sessions) {
  RouteOptions upload;
  upload.max_body = maps.limits().max_upload_bytes;
  upload.upload = true;
  RouteOptions named_upload = upload;
  named_upload.query = {"name"};
  router.add(
      http::verb::post, "/api/maps",
      [&maps](const Request&, const RouteMatch& m) {
        const auto name = m.query.find("name");
        const MapRecord r = maps.add(name == m.query.end() ? "" : name->second, *m.upload);
        Response res = json_response(http::status::accepted, map_json(r));
        res.set(http::field::location, "/api/maps/" + std::to_string(r.id));
        return res;
      },
      named_upload);
  router.add_async(
      http::verb::put, "/api/maps/{id}/labels",
      [&maps, &workers](const Request& req, const RouteMatch& m, Reply reply) {
        const std::int64_t id = map_id(m);
        maps.check_labels(id, *m.upload);
        // Decoding a large image would hold an I/O thread for seconds: a worker does it.
        boost::asio::post(workers, [&maps, id, upload = m.upload, reply = std::move(reply), version = req.version()] {
          reply_with(reply, version, [&] { return json_response(http::status::ok, map_json(maps.set_labels(id, *upload))); });
        });
      },
      upload);
  router.add(http::verb::get, "/api/maps", [&maps](const Request&, const RouteMatch&) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& r : maps.list()) list.push_back(map_json(r));
    return json_response(http::status::ok, {{"maps", list}});
  });
  router.add(http::verb::get, "/api/maps/{id}", [&maps](const Request&, const RouteMatch& m) {
    return json_response(http::status::ok, map_json(maps.require(map_id(m))));
  });
  router.add(http::verb::get, "/api/maps/{id}/image", [&maps](const Request&, const RouteMatch& m) {
    const MapRecord r = maps.require(map_id(m));
    const std::string type = r.format == "JPEG" ? "image/jpeg" : r.format == "TIFF" ? "image/tiff" : "image/png";
    return bytes_response(http::status::ok, read_file(maps.store().image_path(r.id)), type);
  });
  // Pictures made by the extraction: there once the map is ready.
  const auto picture = [&](const std::string& route, const std::string& what, std::filesystem::path (MapStore::*path_of)(std::int64_t) const,
                           const char* type) {
    router.add(http::verb::get, route, [&maps, what, path_of, type](const Request&, const RouteMatch& m) {
      const MapRecord r = maps.require(map_id(m));
      if (r.status != "ready")
        throw ServiceError(ServiceError::Kind::kConflict, "Not ready",
                           "the map is " + r.status + "; its " + what + " exists once its words are extracted");
      return bytes_response(http::status::ok, read_file((maps.store().*path_of)(r.id)), type);
    });
  };
  picture("/api/maps/{id}/thumbnail", "thumbnail", &MapStore::thumbnail_path, "image/png");
  picture("/api/maps/{id}/preview", "preview", &MapStore::preview_path, "image/jpeg");
  RouteOptions deletion;
  deletion.query = {"with_sessions"};
  router.add_async(
      http::verb::delete_, "/api/maps/{id}",
      [&maps, &sessions](const Request& req, const RouteMatch& m, Reply reply) {
        const std::int64_t id = map_id(m);
        maps.require(id);
        const bool with_sessions = with_sessions_of(m);
        const std::size_t on_map = sessions.list(id).size();
        if (on_map > 0 && !with_sessions)
          throw ServiceError(ServiceError::Kind::kConflict, "Map has sessions",
                             "map " + std::to_string(id) + " has " + std::to_string(on_map) +
                                 " session(s) (GET /api/sessions?map_id=" + std::to_string(id) +
                                 "): delete them first, or delete them with the map: DELETE /api/maps/" +
                                 std::to_string(id) + "?with_sessions=true");
        // The sessions go first (after any step or results in progress), then the map's files.
        sessions.remove_sessions_of(id, [&maps, id, reply = std::move(reply), version = req.version()] {
          reply_with(reply, version, [&] {
            maps.remove(id);
            return Response{http::status::no_content, version};
          });
        });
      },
      deletion);
}

}  // namespace curio::server
