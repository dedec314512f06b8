// A whole-map labelling survives the trip to disk bit for bit, and a file of
// another map, a truncated one or a damaged one is refused with its name.
#include "core/model/map_labels_file.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/io/checked_file.h"
#include "tests/lib/test_folder.h"

namespace curio {
namespace {

MapLabels some_labels(std::size_t words, std::size_t cells, int topics) {
  MapLabels m;
  for (std::size_t i = 0; i < words; ++i) m.word_labels.push_back(static_cast<TopicLabel>((i * 7919) % topics));
  for (std::size_t c = 0; c < cells; ++c) m.cell_labels.push_back(c % 5 == 0 ? kNoLabel : static_cast<TopicLabel>(c % topics));
  for (std::size_t i = 0; i < cells * topics; ++i) m.cell_topic_counts.push_back(static_cast<std::int32_t>(i * 31 % 1000));
  m.token_updates = 123456789012ULL;
  return m;
}

class MapLabelsFile : public ::testing::Test {
 protected:
  testing::TestFolder dir_{"map-labels"};
};

TEST_F(MapLabelsFile, ComesBackBitForBit) {
  const MapLabels m = some_labels(5000, 64, 300);  // labels above 255 need both bytes
  save_map_labels(dir_ / "a.labels", m);
  const MapLabels back = load_map_labels(dir_ / "a.labels", 5000, 64, 300);
  EXPECT_EQ(back.word_labels, m.word_labels);
  EXPECT_EQ(back.cell_labels, m.cell_labels);
  EXPECT_EQ(back.cell_topic_counts, m.cell_topic_counts);
  EXPECT_EQ(back.token_updates, m.token_updates);
  const MapLabels empty = load_map_labels((save_map_labels(dir_ / "e.labels", MapLabels{}), dir_ / "e.labels"), 0, 0, 0);
  EXPECT_TRUE(empty.word_labels.empty() && empty.cell_labels.empty());
}

TEST_F(MapLabelsFile, AnotherMapsTruncatedOrDamagedFileIsRefusedByName) {
  const auto path = dir_ / "b.labels";
  save_map_labels(path, some_labels(1000, 16, 8));
  const auto refused = [&](std::size_t words, std::size_t cells, int topics) {
    try {
      load_map_labels(path, words, cells, topics);
    } catch (const DataFileError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refused(999, 16, 8).find("b.labels"), std::string::npos);
  EXPECT_NE(refused(1000, 16, 9).find("another map"), std::string::npos);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2);
  EXPECT_FALSE(refused(1000, 16, 8).empty()) << "truncated";
  bytes[bytes.size() / 2] ^= 0x10;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  EXPECT_FALSE(refused(1000, 16, 8).empty()) << "damaged";
}

}  // namespace
}  // namespace curio
