// The version of the HTTP API — api/openapi.yaml's info.version, checked
// against it by tests/api/ — sent in every response's Curio-API-Version
// header (WebSocket upgrades included) and in /api/health, so a client can
// tell which contract it is talking to. Raised with every change a client can see.
#pragma once

namespace curio::server {

inline constexpr const char* kApiVersion = "0.2.0";
inline constexpr const char* kApiVersionHeader = "Curio-API-Version";

}  // namespace curio::server
