// What can go wrong between this client and a server before the server has
// said anything about the request itself: it cannot be reached, it did not
// answer in time, or what came back is not an answer this client can read.
#pragma once

#include <stdexcept>
#include <string>

namespace curio::remote {

class TransportError : public std::runtime_error {
 public:
  enum class Kind {
    kUnreachable,  // no connection: the name does not resolve, nothing listens, the network is down
    kTimeout,      // connected, but the answer did not come within the deadline
    kBadAnswer,    // an answer that is not HTTP, is too large, or is not the JSON the API promises
  };
  TransportError(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

}  // namespace curio::remote
