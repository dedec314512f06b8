#include "core/model/model_file.h"

#include <gtest/gtest.h>

#include <sstream>

#include "core/model/batch_learning.h"
#include "tests/core/test_worlds.h"
#include "tests/lib/test_folder.h"

namespace curio {
namespace {

TopicWordModel learned_model() {
  const World world = testing::small_world(1);
  TopicModel model(world.words, testing::params_with(5, 0.07, 0.03), 2);
  BatchOptions options;
  options.max_sweeps = 3;
  learn_batch(model, options);
  return model.topic_word_model();
}

std::string serialised(const TopicWordModel& m) {
  std::ostringstream out;
  write_model(out, m);
  return out.str();
}

TopicWordModel parse(const std::string& bytes) {
  std::istringstream in(bytes);
  return read_model(in);
}

TEST(ModelFile, RoundTripsExactly) {
  const TopicWordModel m = learned_model();
  const TopicWordModel back = parse(serialised(m));
  EXPECT_EQ(back, m);
  EXPECT_EQ(back.total(), m.total());
  EXPECT_GT(m.total(), 0);
}

TEST(ModelFile, ExportedCountsMatchTheModel) {
  const World world = testing::small_world(3);
  TopicModel model(world.words, testing::params_with(4), 2);
  for (CellId c = 0; c < 20; ++c) model.add_cell(c);
  const TopicWordModel m = model.topic_word_model();
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(m.topic_total(k), model.topic_count(k));
    for (VocabId v = 0; v < 200; ++v) EXPECT_EQ(m.count(k, v), model.topic_word_count(k, v));
  }
  EXPECT_EQ(static_cast<std::size_t>(m.total()), model.num_added_words());
}

TEST(ModelFile, SavesAndLoadsFiles) {
  const TopicWordModel m = learned_model();
  const testing::TestFolder dir("model-file");
  const std::string path = dir / "model.curio";
  save_model_file(path, m);
  EXPECT_EQ(load_model_file(path), m);
  EXPECT_THROW(load_model_file(path + ".missing"), ModelFileError);
}

void expect_error(const std::string& bytes, const std::string& fragment) {
  try {
    parse(bytes);
    FAIL() << "accepted a bad model file; expected an error containing '" << fragment << "'";
  } catch (const ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << "expected '" << fragment << "' in: " << e.what();
  }
}

TEST(ModelFile, RejectsBadFilesWithClearErrors) {
  const std::string good = serialised(learned_model());
  expect_error("", "empty");
  expect_error("PNG\x89 not a model\n", "not a curio-topic-model file");
  expect_error("curio-topic-model 9\n", "version 9");
  expect_error(good.substr(0, good.size() / 2), "truncated");
  std::string flipped = good;
  flipped[good.find("\n\n") + 10] ^= 0x01;
  expect_error(flipped, "checksum");
  std::string huge = good;
  huge.replace(huge.find("vocabulary 200"), 14, "vocabulary 999999999");
  expect_error(huge, "out of range");
  std::string nan = good;
  nan.replace(nan.find("alpha "), 6, "alpha x");
  expect_error(nan, "alpha");
}

}  // namespace
}  // namespace curio
