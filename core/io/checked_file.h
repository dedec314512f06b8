// The one container shape all of Curio's own data files share (models,
// dictionaries): a short text header of "key value" lines, a blank line, a
// binary payload, and an FNV-1a checksum line. Readable with `head`, mappable
// from any language, and corruption or truncation is caught before use.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace curio {

// Thrown for any file that is not valid; the message names the file kind and what is wrong.
class DataFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CheckedFile {
  std::string kind;  // first word of the first line, e.g. "curio-topic-model"
  int version = 1;
  std::vector<std::pair<std::string, std::string>> fields;  // in order
  std::vector<unsigned char> payload;

  // The value of `key`; throws DataFileError naming the kind if missing.
  const std::string& field(const std::string& key) const;
  long long integer_field(const std::string& key, long long min, long long max) const;
  double positive_field(const std::string& key) const;
};

std::uint64_t fnv1a64(const unsigned char* data, std::size_t n);

void write_checked(std::ostream& out, const CheckedFile& file);
// Reads a file of the given kind and version; the payload may be at most
// max_payload bytes (checked before it is allocated).
CheckedFile read_checked(std::istream& in, const std::string& kind, int version, std::size_t max_payload);

// File variants: written beside the target and renamed into place.
void save_checked_file(const std::string& path, const CheckedFile& file);
CheckedFile load_checked_file(const std::string& path, const std::string& kind, int version,
                              std::size_t max_payload);

// Little-endian packing helpers for payloads.
void append_u16(std::vector<unsigned char>& out, std::uint16_t v);
std::uint16_t read_u16(const unsigned char* p);
void append_u32(std::vector<unsigned char>& out, std::uint32_t v);
std::uint32_t read_u32(const unsigned char* p);
void append_u64(std::vector<unsigned char>& out, std::uint64_t v);
void append_f64(std::vector<unsigned char>& out, double v);  // its bits: exact, NaN and infinities too
// A u32 byte count, then the bytes.
void append_text(std::vector<unsigned char>& out, const std::string& text);

// Reads a payload of variable-length records front to back. Every read is
// checked against what is left, and every count before anything is allocated
// for it, so a corrupt or hostile file ends in DataFileError, never in a read
// past the end or an allocation of what the count claims.
class PayloadReader {
 public:
  PayloadReader(const std::vector<unsigned char>& payload, std::string kind);
  std::uint8_t u8();
  std::uint16_t u16();
  std::uint32_t u32();
  std::uint64_t u64();
  double f64();
  std::string text();
  // A u32 count of items that each take at least `min_item_bytes` of what is left.
  std::size_t count(std::size_t min_item_bytes);
  bool at_end() const { return at_ == payload_.size(); }
  // Throws DataFileError "<kind> file: <what>".
  [[noreturn]] void fail(const std::string& what) const;

 private:
  const unsigned char* take(std::size_t n);

  const std::vector<unsigned char>& payload_;
  std::string kind_;
  std::size_t at_ = 0;
};

}  // namespace curio
