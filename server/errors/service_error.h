// The errors of the layers below HTTP (the store, the services), in their own
// words: what kind of failure it is and what to tell the client. The HTTP
// adapter turns each kind into its status (router.cc); nothing below it knows
// about HTTP.
#pragma once

#include <stdexcept>
#include <string>

namespace curio::server {

class ServiceError : public std::runtime_error {
 public:
  enum class Kind {
    kBadRequest,    // the request itself is malformed, e.g. a query parameter (400)
    kInvalid,       // the request's content is wrong (422); field() names what
    kNotFound,      // what it names does not exist (404)
    kConflict,      // not possible in the current state (409)
    kBusy,          // a limit is reached for now; retry later (503 + Retry-After)
    kUnsupportedMedia,  // a file of a kind the server does not read (415)
    kTooLarge,      // over a size limit (413)
    kStorageFull,   // the disk is full (507; logged: the operator's to fix)
    kStoredLimit,   // the server keeps no more of these (507, as a full disk, but a limit of its own: not logged)
    kUnavailable,   // the server cannot do it at all now, e.g. a read-only data folder (503)
    kInternal,      // a fault of the server's own (500; the message is logged, not shown)
  };
  ServiceError(Kind kind, std::string title, const std::string& detail, std::string field = "")
      : std::runtime_error(detail), kind_(kind), title_(std::move(title)), field_(std::move(field)) {}
  Kind kind() const { return kind_; }
  const std::string& title() const { return title_; }
  const std::string& field() const { return field_; }  // the request field at fault, if one is

 private:
  Kind kind_;
  std::string title_, field_;
};

}  // namespace curio::server
