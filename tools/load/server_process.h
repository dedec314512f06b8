// A curio-server that curio-load starts for itself: on a free loopback port
// (--port 0, the port read from its first line), with a data folder of its
// own that is removed when it stops.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tools/load/loopback_address.h"

namespace curio::load {

class ServerProcess {
 public:
  // Starts `binary` with `extra_flags`; throws std::runtime_error with the
  // server's own words if it does not come up within 30 s.
  ServerProcess(const std::filesystem::path& binary, const std::vector<std::string>& extra_flags);
  ~ServerProcess();  // stop()
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  pid_t pid() const { return pid_; }
  const LoopbackAddress& address() const { return address_; }
  // SIGTERM, then SIGKILL after 10 s; removes the data folder. Idempotent.
  void stop();
  // SIGKILL at once (the time bound ran out); callable from any thread.
  void kill_now() const;

 private:
  pid_t pid_ = -1;
  LoopbackAddress address_;
  std::filesystem::path dir_;
};

}  // namespace curio::load
