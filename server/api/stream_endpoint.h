// The WebSocket endpoint /api/sessions/{id}/stream: checks the target (the
// request guard has already checked its host, origin and token), then hands the
// connection to a WebsocketViewer of that session.
#pragma once

#include <optional>
#include <string_view>

#include "server/sessions/session_service.h"
#include "server/http/http_server.h"
#include "server/stream/frame_queue.h"

namespace curio::server {

// The id in a stream target PREFIX{id}/stream (prefix "/api/sessions/" or
// "/api/experiments/"): digits only, at most 18 of them; nullopt otherwise.
std::optional<std::int64_t> stream_target_id(const std::string& path, std::string_view prefix);
// The 503 for a stream past max_viewers, with Retry-After.
Response too_many_viewers(std::size_t max_viewers, unsigned version);

// max_viewers bounds the open streams over all sessions; more are refused (503).
UpgradeHandler make_stream_endpoint(SessionService& sessions, StreamHub& hub, QueueLimits queue = {},
                                    std::size_t max_viewers = 4096);

}  // namespace curio::server
