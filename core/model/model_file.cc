#include "core/model/model_file.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <istream>
#include <ostream>

namespace curio {
namespace {

constexpr const char* kMagic = "curio-topic-model";
constexpr int kVersion = 1;

std::uint64_t fnv1a(const unsigned char* data, std::size_t n, std::uint64_t h = 0xcbf29ce484222325ULL) {
  for (std::size_t i = 0; i < n; ++i) h = (h ^ data[i]) * 0x100000001b3ULL;
  return h;
}

std::string format_double(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// Reads "key value" and returns value; throws naming the expected key.
std::string expect_line(std::istream& in, const std::string& key) {
  std::string line;
  if (!std::getline(in, line) || line.size() > 256)
    throw ModelFileError("model file: header ends before '" + key + "'");
  if (line.rfind(key + " ", 0) != 0)
    throw ModelFileError("model file: expected '" + key + " ...' but found '" + line.substr(0, 60) + "'");
  return line.substr(key.size() + 1);
}

template <typename T>
T parse_number(const std::string& text, const std::string& key) {
  T value{};
  const auto* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) throw ModelFileError("model file: '" + key + "' is not a number: " + text);
  return value;
}

double parse_double(const std::string& text, const std::string& key) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(v))
    throw ModelFileError("model file: '" + key + "' is not a finite number: " + text);
  return v;
}

}  // namespace

void write_model(std::ostream& out, const TopicWordModel& model) {
  if (model.counts.size() != static_cast<std::size_t>(model.num_topics) * model.vocab_size)
    throw std::invalid_argument("write_model: counts must hold K×V entries");
  out << kMagic << ' ' << kVersion << '\n'
      << "topics " << model.num_topics << '\n'
      << "vocabulary " << model.vocab_size << '\n'
      << "alpha " << format_double(model.alpha) << '\n'
      << "beta " << format_double(model.beta) << '\n'
      << "counts int32-le topic-major\n\n";
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  std::vector<unsigned char> bytes(model.counts.size() * 4);
  for (std::size_t i = 0; i < model.counts.size(); ++i) {
    const auto u = static_cast<std::uint32_t>(model.counts[i]);
    for (int b = 0; b < 4; ++b) bytes[i * 4 + b] = static_cast<unsigned char>(u >> (8 * b));
  }
  hash = fnv1a(bytes.data(), bytes.size(), hash);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  char trailer[64];
  std::snprintf(trailer, sizeof trailer, "\nfnv1a64 %016llx\n", static_cast<unsigned long long>(hash));
  out << trailer;
  if (!out) throw std::runtime_error("write_model: the stream failed while writing");
}

TopicWordModel read_model(std::istream& in) {
  std::string line;
  if (!std::getline(in, line) || line.size() > 256) throw ModelFileError("model file: empty or not a model file");
  if (line.rfind(std::string(kMagic) + " ", 0) != 0)
    throw ModelFileError("model file: does not start with '" + std::string(kMagic) + "': not a Curio model");
  const int version = parse_number<int>(line.substr(std::string(kMagic).size() + 1), "version");
  if (version != kVersion)
    throw ModelFileError("model file: version " + std::to_string(version) + " is not supported (this build reads " +
                         std::to_string(kVersion) + ")");
  TopicWordModel model;
  model.num_topics = parse_number<int>(expect_line(in, "topics"), "topics");
  model.vocab_size = parse_number<std::size_t>(expect_line(in, "vocabulary"), "vocabulary");
  model.alpha = parse_double(expect_line(in, "alpha"), "alpha");
  model.beta = parse_double(expect_line(in, "beta"), "beta");
  if (expect_line(in, "counts") != "int32-le topic-major")
    throw ModelFileError("model file: unsupported counts layout (expected 'int32-le topic-major')");
  if (!std::getline(in, line) || !line.empty()) throw ModelFileError("model file: missing blank line after header");
  if (model.num_topics < 1 || model.num_topics > 1024)
    throw ModelFileError("model file: topics must be in [1, 1024], got " + std::to_string(model.num_topics));
  if (model.vocab_size < 1 || model.vocab_size > kMaxModelCounts / model.num_topics)
    throw ModelFileError("model file: vocabulary size " + std::to_string(model.vocab_size) + " is out of range");
  if (!(model.alpha > 0) || !(model.beta > 0)) throw ModelFileError("model file: alpha and beta must be positive");

  const std::size_t n = static_cast<std::size_t>(model.num_topics) * model.vocab_size;
  std::vector<unsigned char> bytes(n * 4);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (static_cast<std::size_t>(in.gcount()) != bytes.size())
    throw ModelFileError("model file: truncated: expected " + std::to_string(bytes.size()) + " bytes of counts, got " +
                         std::to_string(in.gcount()));
  if (!std::getline(in, line) || !line.empty() || !std::getline(in, line) || line.rfind("fnv1a64 ", 0) != 0)
    throw ModelFileError("model file: missing checksum line after the counts (truncated?)");
  char expected[32];
  std::snprintf(expected, sizeof expected, "%016llx",
                static_cast<unsigned long long>(fnv1a(bytes.data(), bytes.size())));
  if (line.substr(8) != expected)
    throw ModelFileError("model file: checksum mismatch: the counts are corrupt");
  model.counts.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t u = 0;
    for (int b = 0; b < 4; ++b) u |= static_cast<std::uint32_t>(bytes[i * 4 + b]) << (8 * b);
    model.counts[i] = static_cast<std::int32_t>(u);
    if (model.counts[i] < 0) throw ModelFileError("model file: negative count at index " + std::to_string(i));
  }
  return model;
}

void save_model_file(const std::string& path, const TopicWordModel& model) {
  // Write beside the target and rename, so a crash never leaves half a model.
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write model file '" + tmp + "'");
    write_model(out, model);
    out.flush();
    if (!out) throw std::runtime_error("failed writing model file '" + tmp + "'");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot move model file into place at '" + path + "'");
}

TopicWordModel load_model_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelFileError("cannot open model file '" + path + "'");
  return read_model(in);
}

}  // namespace curio
