#include "core/io/checked_file.h"

#include "core/io/atomic_file.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>
#include <utility>

namespace curio {
namespace {

constexpr std::size_t kMaxHeaderLine = 256;
constexpr std::size_t kMaxHeaderLines = 64;
constexpr std::size_t kTrailerSize = 26;  // "\nfnv1a64 " + 16 hex digits + "\n"

}  // namespace

std::uint64_t fnv1a64(const unsigned char* data, std::size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (std::size_t i = 0; i < n; ++i) h = (h ^ data[i]) * 0x100000001b3ULL;
  return h;
}

const std::string& CheckedFile::field(const std::string& key) const {
  for (const auto& [k, v] : fields)
    if (k == key) return v;
  throw DataFileError(kind + " file: header has no '" + key + "' line");
}

long long CheckedFile::integer_field(const std::string& key, long long min, long long max) const {
  const std::string& text = field(key);
  long long value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size())
    throw DataFileError(kind + " file: '" + key + "' is not an integer: " + text);
  if (value < min || value > max)
    throw DataFileError(kind + " file: '" + key + "' = " + text + " is out of range [" + std::to_string(min) + ", " +
                        std::to_string(max) + "]");
  return value;
}

double CheckedFile::positive_field(const std::string& key) const {
  const std::string& text = field(key);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(v) || !(v > 0))
    throw DataFileError(kind + " file: '" + key + "' must be a positive number, got: " + text);
  return v;
}

void write_checked(std::ostream& out, const CheckedFile& file) {
  out << file.kind << ' ' << file.version << '\n';
  for (const auto& [k, v] : file.fields) out << k << ' ' << v << '\n';
  out << '\n';
  out.write(reinterpret_cast<const char*>(file.payload.data()), static_cast<std::streamsize>(file.payload.size()));
  char trailer[32];
  std::snprintf(trailer, sizeof trailer, "\nfnv1a64 %016llx\n",
                static_cast<unsigned long long>(fnv1a64(file.payload.data(), file.payload.size())));
  out << trailer;
  if (!out) throw std::runtime_error("writing " + file.kind + " file: the stream failed");
}

CheckedFile read_checked(std::istream& in, const std::string& kind, int version, std::size_t max_payload) {
  CheckedFile file;
  file.kind = kind;
  std::string line;
  if (!std::getline(in, line) || line.empty()) throw DataFileError(kind + " file: empty or not a " + kind + " file");
  if (line.size() > kMaxHeaderLine || line.rfind(kind + " ", 0) != 0)
    throw DataFileError(kind + " file: does not start with '" + kind + "': not a " + kind + " file");
  const std::string v = line.substr(kind.size() + 1);
  if (v != std::to_string(version))
    throw DataFileError(kind + " file: version " + v + " is not supported (this build reads " +
                        std::to_string(version) + ")");
  file.version = version;
  for (std::size_t n = 0;; ++n) {
    if (!std::getline(in, line)) throw DataFileError(kind + " file: header ends before the blank line (truncated?)");
    if (line.empty()) break;
    if (line.size() > kMaxHeaderLine || n >= kMaxHeaderLines)
      throw DataFileError(kind + " file: header is malformed (line too long or too many lines)");
    const auto space = line.find(' ');
    if (space == std::string::npos || space == 0) throw DataFileError(kind + " file: malformed header line '" + line + "'");
    file.fields.emplace_back(line.substr(0, space), line.substr(space + 1));
  }
  // The payload runs to the fixed-size checksum trailer at the end.
  const auto start = in.tellg();
  in.seekg(0, std::ios::end);
  const auto end = in.tellg();
  if (start < 0 || end < start) throw DataFileError(kind + " file: cannot determine its size");
  const auto rest = static_cast<std::size_t>(end - start);
  if (rest < kTrailerSize) throw DataFileError(kind + " file: truncated: the checksum line is missing");
  if (rest - kTrailerSize > max_payload)
    throw DataFileError(kind + " file: payload of " + std::to_string(rest - kTrailerSize) +
                        " bytes exceeds the limit of " + std::to_string(max_payload));
  in.seekg(start);
  file.payload.resize(rest - kTrailerSize);
  in.read(reinterpret_cast<char*>(file.payload.data()), static_cast<std::streamsize>(file.payload.size()));
  char trailer[kTrailerSize + 1] = {};
  in.read(trailer, kTrailerSize);
  if (!in) throw DataFileError(kind + " file: truncated while reading");
  if (std::memcmp(trailer, "\nfnv1a64 ", 9) != 0 || trailer[kTrailerSize - 1] != '\n')
    throw DataFileError(kind + " file: the checksum line is missing or malformed (truncated?)");
  char expected[17];
  std::snprintf(expected, sizeof expected, "%016llx",
                static_cast<unsigned long long>(fnv1a64(file.payload.data(), file.payload.size())));
  if (std::memcmp(trailer + 9, expected, 16) != 0) throw DataFileError(kind + " file: checksum mismatch: the data is corrupt");
  return file;
}

void save_checked_file(const std::string& path, const CheckedFile& file) {
  // Through write_file_atomically: fsynced before the rename (a crash leaves the
  // old file or the new one, never a torn one) and a full disk is reported as
  // std::system_error(ENOSPC), which the server answers with 507.
  std::ostringstream out(std::ios::binary);
  write_checked(out, file);
  write_file_atomically(path, std::move(out).str());
}

CheckedFile load_checked_file(const std::string& path, const std::string& kind, int version,
                              std::size_t max_payload) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataFileError("cannot open " + kind + " file '" + path + "'");
  return read_checked(in, kind, version, max_payload);
}

void append_u16(std::vector<unsigned char>& out, std::uint16_t v) {
  out.push_back(static_cast<unsigned char>(v));
  out.push_back(static_cast<unsigned char>(v >> 8));
}

std::uint16_t read_u16(const unsigned char* p) { return static_cast<std::uint16_t>(p[0] | p[1] << 8); }

void append_u32(std::vector<unsigned char>& out, std::uint32_t v) {
  for (int b = 0; b < 4; ++b) out.push_back(static_cast<unsigned char>(v >> (8 * b)));
}

std::uint32_t read_u32(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

void append_u64(std::vector<unsigned char>& out, std::uint64_t v) {
  for (int b = 0; b < 8; ++b) out.push_back(static_cast<unsigned char>(v >> (8 * b)));
}

void append_f64(std::vector<unsigned char>& out, double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  append_u64(out, bits);
}

void append_text(std::vector<unsigned char>& out, const std::string& text) {
  append_u32(out, static_cast<std::uint32_t>(text.size()));
  out.insert(out.end(), text.begin(), text.end());
}

PayloadReader::PayloadReader(const std::vector<unsigned char>& payload, std::string kind)
    : payload_(payload), kind_(std::move(kind)) {}

void PayloadReader::fail(const std::string& what) const { throw DataFileError(kind_ + " file: " + what); }

const unsigned char* PayloadReader::take(std::size_t n) {
  if (n > payload_.size() - at_)
    fail("payload ends at byte " + std::to_string(payload_.size()) + " inside a record (truncated or corrupt)");
  const unsigned char* p = payload_.data() + at_;
  at_ += n;
  return p;
}

std::uint8_t PayloadReader::u8() { return *take(1); }
std::uint16_t PayloadReader::u16() { return read_u16(take(2)); }
std::uint32_t PayloadReader::u32() { return read_u32(take(4)); }

std::uint64_t PayloadReader::u64() {
  const unsigned char* p = take(8);
  std::uint64_t v = 0;
  for (int b = 7; b >= 0; --b) v = v << 8 | p[b];
  return v;
}

double PayloadReader::f64() {
  const std::uint64_t bits = u64();
  double v = 0;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

std::string PayloadReader::text() {
  const std::size_t n = count(1);
  const unsigned char* p = take(n);
  return std::string(reinterpret_cast<const char*>(p), n);
}

std::size_t PayloadReader::count(std::size_t min_item_bytes) {
  const std::size_t n = u32();
  if (min_item_bytes > 0 && n > (payload_.size() - at_) / min_item_bytes)
    fail("a count of " + std::to_string(n) + " items exceeds what is left of the payload (corrupt)");
  return n;
}

}  // namespace curio
