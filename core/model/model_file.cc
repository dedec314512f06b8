#include "core/model/model_file.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/io/checked_file.h"

namespace curio {
namespace {

constexpr const char* kKind = "curio-topic-model";
constexpr int kVersion = 1;

std::string format_double(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

CheckedFile to_file(const TopicWordModel& model) {
  if (model.counts.size() != static_cast<std::size_t>(model.num_topics) * model.vocab_size)
    throw std::invalid_argument("write_model: counts must hold K×V entries");
  CheckedFile file;
  file.kind = kKind;
  file.version = kVersion;
  file.fields = {{"topics", std::to_string(model.num_topics)},
                 {"vocabulary", std::to_string(model.vocab_size)},
                 {"alpha", format_double(model.alpha)},
                 {"beta", format_double(model.beta)},
                 {"counts", "int32-le topic-major"}};
  file.payload.reserve(model.counts.size() * 4);
  for (std::int32_t c : model.counts) append_u32(file.payload, static_cast<std::uint32_t>(c));
  return file;
}

TopicWordModel from_file(const CheckedFile& file) {
  TopicWordModel model;
  try {
    model.num_topics = static_cast<int>(file.integer_field("topics", 1, 1024));
    model.vocab_size = static_cast<std::size_t>(
        file.integer_field("vocabulary", 1, static_cast<long long>(kMaxModelCounts / model.num_topics)));
    model.alpha = file.positive_field("alpha");
    model.beta = file.positive_field("beta");
    if (file.field("counts") != "int32-le topic-major")
      throw DataFileError("model file: unsupported counts layout (expected 'int32-le topic-major')");
  } catch (const DataFileError& e) {
    throw ModelFileError(e.what());
  }
  const std::size_t n = static_cast<std::size_t>(model.num_topics) * model.vocab_size;
  if (file.payload.size() != n * 4)
    throw ModelFileError("model file: truncated or padded: expected " + std::to_string(n * 4) +
                         " bytes of counts, found " + std::to_string(file.payload.size()));
  model.counts.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    model.counts[i] = static_cast<std::int32_t>(read_u32(file.payload.data() + 4 * i));
    if (model.counts[i] < 0) throw ModelFileError("model file: negative count at index " + std::to_string(i));
  }
  return model;
}

}  // namespace

void write_model(std::ostream& out, const TopicWordModel& model) { write_checked(out, to_file(model)); }

TopicWordModel read_model(std::istream& in) {
  try {
    return from_file(read_checked(in, kKind, kVersion, kMaxModelCounts * 4));
  } catch (const ModelFileError&) {
    throw;
  } catch (const DataFileError& e) {
    throw ModelFileError(e.what());
  }
}

void save_model_file(const std::string& path, const TopicWordModel& model) { save_checked_file(path, to_file(model)); }

TopicWordModel load_model_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelFileError("cannot open model file '" + path + "'");
  return read_model(in);
}

}  // namespace curio
