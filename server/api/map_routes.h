// /api/maps: upload (raw image body, spooled), labels (decoded on a worker
// before they replace the old ones), list, one map, its image, thumbnail and
// preview, delete (refused while sessions use the map, unless they go with it).
// Thin: MapCatalog does the work.
#pragma once

#include <boost/asio/thread_pool.hpp>

#include "server/http/router.h"
#include "server/maps/map_catalog.h"
#include "server/sessions/session_service.h"

namespace curio::server {

void add_map_routes(Router& router, MapCatalog& maps, boost::asio::thread_pool& workers, SessionService& sessions);

}  // namespace curio::server
