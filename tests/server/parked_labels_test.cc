// A checkpoint labelling parked in the scratch folder comes back whole, leaves
// no file behind however it ends, and stays in memory when it cannot be written.
#include "server/sessions/parked_labels.h"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/lib/test_folder.h"

namespace curio::server {
namespace {

MapLabels labels_of(std::size_t words) {
  MapLabels m;
  for (std::size_t i = 0; i < words; ++i) m.word_labels.push_back(static_cast<TopicLabel>(i % 16));
  m.cell_labels = {1, 2, kNoLabel};
  m.cell_topic_counts.assign(3 * 16, 4);
  m.token_updates = 99;
  return m;
}

class ParkedLabelsTest : public ::testing::Test {
 protected:
  testing::TestFolder dir_{"parked"};
};

TEST_F(ParkedLabelsTest, ComeBackWholeAndLeaveNoFile) {
  const auto file = dir_ / "sessions" / "session-1-checkpoint-3.labels";
  ParkedLabels parked(labels_of(1000), file);
  EXPECT_TRUE(parked.on_disk());
  EXPECT_TRUE(std::filesystem::exists(file));
  ParkedLabels moved = std::move(parked);  // as OnceWork hands its result over
  const MapLabels back = moved.take();
  EXPECT_EQ(back.word_labels, labels_of(1000).word_labels);
  EXPECT_EQ(back.cell_labels, labels_of(1000).cell_labels);
  EXPECT_EQ(back.cell_topic_counts, labels_of(1000).cell_topic_counts);
  EXPECT_EQ(back.token_updates, 99u);
  EXPECT_FALSE(std::filesystem::exists(file));
  {
    ParkedLabels never_taken(labels_of(10), dir_ / "sessions" / "session-2-checkpoint-3.labels");
    EXPECT_TRUE(std::filesystem::exists(dir_ / "sessions" / "session-2-checkpoint-3.labels"));
  }  // a deleted session's labellings go with it
  EXPECT_TRUE(std::filesystem::is_empty(dir_ / "sessions"));
}

TEST_F(ParkedLabelsTest, StayInMemoryWhenTheyCannotBeWritten) {
  // A file where the folder should be: unwritable even for root (as a full disk is).
  std::ofstream(dir_ / "not-a-folder") << "x";
  ParkedLabels parked(labels_of(100), dir_ / "not-a-folder" / "session-1-checkpoint-3.labels");
  EXPECT_FALSE(parked.on_disk());
  EXPECT_EQ(parked.take().word_labels, labels_of(100).word_labels);
  ParkedLabels unparked(labels_of(5), {});  // no scratch folder: in memory
  EXPECT_FALSE(unparked.on_disk());
  EXPECT_EQ(unparked.take().word_labels.size(), 5u);
}

TEST_F(ParkedLabelsTest, AFileThatWentMissingIsAnErrorNamingIt) {
  const auto file = dir_ / "session-1-checkpoint-3.labels";
  ParkedLabels parked(labels_of(100), file);
  std::filesystem::remove(file);
  try {
    parked.take();
    FAIL() << "taken without its file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace curio::server
