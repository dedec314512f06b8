// The WebSocket endpoint /api/sessions/{id}/stream: checks the target and the
// Origin (a browser page of another site may not watch), then hands the
// connection to a WebsocketViewer of that session.
#pragma once

#include "server/app/session_manager.h"
#include "server/http/http_server.h"

namespace curio::server {

// max_viewers bounds the open streams over all sessions; more are refused.
UpgradeHandler make_stream_endpoint(SessionManager& sessions, StreamHub& hub, std::size_t queue_capacity = 64,
                                    std::size_t max_viewers = 4096);

}  // namespace curio::server
