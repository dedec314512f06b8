#include "core/model/map_labels_file.h"

#include <string>

#include "core/io/checked_file.h"

namespace curio {
namespace {

constexpr const char* kMapLabelsKind = "curio-map-labels";
constexpr int kMapLabelsVersion = 1;

std::size_t map_labels_bytes(std::size_t words, std::size_t cells, int topics) {
  return 2 * words + 2 * cells + 4 * cells * static_cast<std::size_t>(topics);
}

}  // namespace

void save_map_labels(const std::filesystem::path& path, const MapLabels& labels) {
  CheckedFile f;
  f.kind = kMapLabelsKind;
  f.version = kMapLabelsVersion;
  const std::size_t cells = labels.cell_labels.size();
  const std::size_t topics = cells == 0 ? 0 : labels.cell_topic_counts.size() / cells;
  f.fields = {{"words", std::to_string(labels.word_labels.size())},
              {"cells", std::to_string(cells)},
              {"topics", std::to_string(topics)},
              {"token_updates", std::to_string(labels.token_updates)}};
  f.payload.reserve(map_labels_bytes(labels.word_labels.size(), cells, static_cast<int>(topics)));
  for (TopicLabel z : labels.word_labels) append_u16(f.payload, z);
  for (TopicLabel z : labels.cell_labels) append_u16(f.payload, z);
  for (std::int32_t n : labels.cell_topic_counts) append_u32(f.payload, static_cast<std::uint32_t>(n));
  save_checked_file(path.string(), f);
}

MapLabels load_map_labels(const std::filesystem::path& path, std::size_t words, std::size_t cells, int topics) {
  const std::size_t expected = map_labels_bytes(words, cells, topics);
  CheckedFile f;
  try {
    f = load_checked_file(path.string(), kMapLabelsKind, kMapLabelsVersion, expected);
  } catch (const DataFileError& e) {
    throw DataFileError(path.string() + ": " + e.what());
  }
  const auto mismatch = [&](const std::string& what) {
    return DataFileError(path.string() + ": " + what + " (expected " + std::to_string(words) + " words, " +
                         std::to_string(cells) + " cells, " + std::to_string(topics) + " topics)");
  };
  if (f.integer_field("words", 0, 1LL << 40) != static_cast<long long>(words) ||
      f.integer_field("cells", 0, 1LL << 40) != static_cast<long long>(cells) ||
      f.integer_field("topics", 0, 1 << 16) != topics)
    throw mismatch("a labelling of another map or model");
  if (f.payload.size() != expected) throw mismatch("payload of " + std::to_string(f.payload.size()) + " bytes");
  MapLabels labels;
  labels.token_updates = static_cast<std::uint64_t>(f.integer_field("token_updates", 0, (1LL << 62)));
  const unsigned char* p = f.payload.data();
  labels.word_labels.resize(words);
  for (auto& z : labels.word_labels) z = read_u16(p), p += 2;
  labels.cell_labels.resize(cells);
  for (auto& z : labels.cell_labels) z = read_u16(p), p += 2;
  labels.cell_topic_counts.resize(cells * static_cast<std::size_t>(topics));
  for (auto& n : labels.cell_topic_counts) n = static_cast<std::int32_t>(read_u32(p)), p += 4;
  return labels;
}

}  // namespace curio
