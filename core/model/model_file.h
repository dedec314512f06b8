// Export and import of a learned model (Φ counts and hyper-parameters). The
// format is documented in docs/model-format.md: a short text header, the K×V
// counts as little-endian int32, and an FNV-1a checksum line.
#pragma once

#include <iosfwd>
#include <stdexcept>
#include <string>

#include "core/model/topic_word_model.h"

namespace curio {

// Thrown for any file that is not a valid model; the message says what is wrong.
class ModelFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::size_t kMaxModelCounts = std::size_t{1} << 28;  // K·V, 1 GiB of counts

void write_model(std::ostream& out, const TopicWordModel& model);
TopicWordModel read_model(std::istream& in);

void save_model_file(const std::string& path, const TopicWordModel& model);
TopicWordModel load_model_file(const std::string& path);

}  // namespace curio
