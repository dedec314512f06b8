// An ended session's kept view: every field back bit for bit (NaN and
// infinities too), the same bytes from the same view, and every kind of bad
// file — truncated anywhere, corrupt, another session's, a lying count — a
// DataFileError, after which a restart replays the run instead.
#include "server/sessions/run_view_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <tuple>

#include "core/io/checked_file.h"
#include "server/wire/session_json.h"
#include "tests/lib/test_folder.h"

namespace curio::server {
namespace {

const CellGrid kGrid = CellGrid::from_cells(5, 4, 8);

StepView a_step(std::size_t step, CellId cell) {
  StepView s;
  s.record.step = step;
  s.record.cell = cell;
  s.record.revisit = step % 2 == 1;
  s.record.words = 40 + step;
  s.record.labels = {0, 2, 1, 65535};
  s.record.candidates = {{1, 0.25, 3.5, 0}, {6, 0.75, std::numeric_limits<double>::infinity(), 1.5}};
  s.record.next = 6;
  s.record.topic_weights = {0.5, 0.25, 0.25};
  s.record.path_word_perplexity = 17.125;
  s.record.refinement_tokens = 123456789012ULL;
  s.record.refine_seconds = 0.1;
  s.record.plan_seconds = 1e-300;
  s.word_perplexity = {3.0, std::nan("")};
  s.topic_perplexity = {-0.0, 2.0};
  s.online_vs_truth = Agreement{0.5, 0.3};
  s.topic_colours = {"#ff0000", "#00ff00", ""};
  s.late_steps = 7;
  return s;
}

RunView a_view() {
  RunView v;
  v.path = {0, 1, 6, 1};
  for (std::size_t i = 0; i < v.path.size(); ++i)
    v.history.push_back({i, kGrid.coord(v.path[i]), 10.0 + i,
                         i == 0 ? std::nullopt : std::optional<Agreement>(Agreement{0.1 * i, 0.01 * i})});
  v.seen[1] = {kGrid.coord(1), 0, 3.5, 2.5, 1.5};
  v.seen[19] = {kGrid.coord(19), 3, std::numeric_limits<double>::quiet_NaN(), 0, -1};
  v.cell_topics[0] = {3, 0, 1};
  v.cell_topics[6] = {};
  v.topic_colours = {"#112233", "#445566", "#778899"};
  v.label_grid = std::string(16 + 2 * kGrid.num_cells(), '\x01');
  v.last_step = a_step(3, 1);
  v.late_steps = 2;
  v.has_truth = true;
  return v;
}

// Bit for bit: JSON would print NaN as null and lose -0.
std::string f64_bits(double x) {
  std::vector<unsigned char> b;
  append_f64(b, x);
  return std::string(b.begin(), b.end());
}

void expect_same_step(const StepView& a, const StepView& b) {
  EXPECT_EQ(a.record.step, b.record.step);
  EXPECT_EQ(a.record.cell, b.record.cell);
  EXPECT_EQ(a.record.revisit, b.record.revisit);
  EXPECT_EQ(a.record.words, b.record.words);
  EXPECT_EQ(a.record.labels, b.record.labels);
  ASSERT_EQ(a.record.candidates.size(), b.record.candidates.size());
  for (std::size_t i = 0; i < a.record.candidates.size(); ++i) {
    EXPECT_EQ(a.record.candidates[i].cell, b.record.candidates[i].cell);
    EXPECT_EQ(f64_bits(a.record.candidates[i].weight), f64_bits(b.record.candidates[i].weight));
    EXPECT_EQ(f64_bits(a.record.candidates[i].perplexity), f64_bits(b.record.candidates[i].perplexity));
    EXPECT_EQ(f64_bits(a.record.candidates[i].repulsion), f64_bits(b.record.candidates[i].repulsion));
  }
  EXPECT_EQ(a.record.next, b.record.next);
  EXPECT_EQ(a.record.topic_weights, b.record.topic_weights);
  EXPECT_EQ(f64_bits(a.record.path_word_perplexity), f64_bits(b.record.path_word_perplexity));
  EXPECT_EQ(a.record.refinement_tokens, b.record.refinement_tokens);
  EXPECT_EQ(f64_bits(a.record.refine_seconds), f64_bits(b.record.refine_seconds));
  EXPECT_EQ(f64_bits(a.record.plan_seconds), f64_bits(b.record.plan_seconds));
  ASSERT_EQ(a.word_perplexity.size(), b.word_perplexity.size());
  for (std::size_t i = 0; i < a.word_perplexity.size(); ++i) EXPECT_EQ(f64_bits(a.word_perplexity[i]), f64_bits(b.word_perplexity[i]));
  ASSERT_EQ(a.topic_perplexity.size(), b.topic_perplexity.size());
  for (std::size_t i = 0; i < a.topic_perplexity.size(); ++i)
    EXPECT_EQ(f64_bits(a.topic_perplexity[i]), f64_bits(b.topic_perplexity[i]));
  ASSERT_EQ(a.online_vs_truth.has_value(), b.online_vs_truth.has_value());
  if (a.online_vs_truth) {
    EXPECT_EQ(a.online_vs_truth->mi_bits, b.online_vs_truth->mi_bits);
    EXPECT_EQ(a.online_vs_truth->nmi, b.online_vs_truth->nmi);
  }
  EXPECT_EQ(a.topic_colours, b.topic_colours);
  EXPECT_EQ(a.late_steps, b.late_steps);
}

std::string view_file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void overwrite_view_file(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}

class RunViewFileTest : public ::testing::Test {
 protected:
  testing::TestFolder dir_{"run-view"};
  std::filesystem::path file_ = run_view_file(dir_.path());
};

TEST_F(RunViewFileTest, EveryFieldComesBackBitForBit) {
  const RunView v = a_view();
  save_run_view(file_, 9, kGrid, v);
  const RunView back = load_run_view(file_, 9, kGrid, v.path.size());
  EXPECT_EQ(back.path, v.path);
  ASSERT_EQ(back.history.size(), v.history.size());
  for (std::size_t i = 0; i < v.history.size(); ++i) {
    EXPECT_EQ(back.history[i].step, v.history[i].step);
    EXPECT_EQ(back.history[i].cell, v.history[i].cell);
    EXPECT_EQ(back.history[i].path_word_perplexity, v.history[i].path_word_perplexity);
    ASSERT_EQ(back.history[i].online_vs_truth.has_value(), v.history[i].online_vs_truth.has_value()) << i;
    if (v.history[i].online_vs_truth) {
      EXPECT_EQ(back.history[i].online_vs_truth->nmi, v.history[i].online_vs_truth->nmi);
    }
  }
  ASSERT_EQ(back.seen.size(), v.seen.size());
  for (const auto& [cell, s] : v.seen) {
    ASSERT_TRUE(back.seen.contains(cell)) << cell;
    const SeenCell& b = back.seen.at(cell);
    EXPECT_EQ(b.cell, s.cell);
    EXPECT_EQ(b.step, s.step);
    EXPECT_EQ(f64_bits(b.planner), f64_bits(s.planner));
    EXPECT_EQ(f64_bits(b.word), f64_bits(s.word));
    EXPECT_EQ(f64_bits(b.topic), f64_bits(s.topic));
  }
  EXPECT_EQ(back.cell_topics, v.cell_topics);
  EXPECT_EQ(back.topic_colours, v.topic_colours);
  EXPECT_EQ(back.label_grid, v.label_grid);
  ASSERT_TRUE(back.last_step.has_value());
  expect_same_step(*back.last_step, *v.last_step);
  EXPECT_EQ(back.late_steps, v.late_steps);
  EXPECT_EQ(back.has_truth, v.has_truth);
  // The same view makes the same bytes, whatever order its hash maps iterate in.
  const std::string first = view_file_bytes(file_);
  RunView reordered = v;
  reordered.seen.rehash(1024);
  reordered.cell_topics.rehash(1024);
  save_run_view(file_, 9, kGrid, reordered);
  EXPECT_EQ(view_file_bytes(file_), first);
}

TEST_F(RunViewFileTest, AViewOfAnotherSessionGridOrLengthIsRefused) {
  const RunView v = a_view();
  save_run_view(file_, 9, kGrid, v);
  for (const auto& [session, grid, steps] : std::vector<std::tuple<std::int64_t, CellGrid, std::size_t>>{
           {10, kGrid, 4}, {9, CellGrid::from_cells(4, 5, 8), 4}, {9, kGrid, 5}, {9, kGrid, 3}}) {
    try {
      load_run_view(file_, session, grid, steps);
      ADD_FAILURE() << "accepted for session " << session << ", " << steps << " steps";
    } catch (const DataFileError& e) {
      EXPECT_NE(std::string(e.what()).find("another session, grid or length"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(file_.string()), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(load_run_view(dir_ / "missing.curio", 9, kGrid, 4), DataFileError);
}

TEST_F(RunViewFileTest, TruncatedOrCorruptFilesAreRefusedWherever) {
  save_run_view(file_, 9, kGrid, a_view());
  const std::string good = view_file_bytes(file_);
  for (std::size_t n = 0; n < good.size(); ++n) {
    overwrite_view_file(file_, good.substr(0, n));
    EXPECT_THROW(load_run_view(file_, 9, kGrid, 4), DataFileError) << "cut at " << n;
  }
  for (std::size_t at = 0; at < good.size(); at += 7) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x20);
    overwrite_view_file(file_, bad);
    EXPECT_THROW(load_run_view(file_, 9, kGrid, 4), DataFileError) << "byte " << at;
  }
}

// The checksum catches accidents; these are files whose checksum is right but
// whose records lie (a bug, or a file made by hand): still refused, and never
// a read past the end or a huge allocation.
TEST_F(RunViewFileTest, RecordsThatLieAreRefusedEvenWithAGoodChecksum) {
  const auto refused = [&](RunView v, const std::string& fragment) {
    save_run_view(file_, 9, kGrid, v);
    try {
      load_run_view(file_, 9, kGrid, 4);
      ADD_FAILURE() << "accepted; expected '" << fragment << "'";
    } catch (const DataFileError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  RunView off_grid = a_view();
  off_grid.path[2] = 20;
  refused(off_grid, "cell 20 is outside the 5x4 grid");
  RunView short_history = a_view();
  short_history.history.pop_back();
  refused(short_history, "do not agree on 4 steps");
  RunView no_last = a_view();
  no_last.last_step.reset();
  refused(no_last, "do not agree on 4 steps");
  RunView bad_grid = a_view();
  bad_grid.label_grid = "CLG1";
  refused(bad_grid, "a label grid of 4 bytes for 20 cells");

  // A count of 2^32 - 1 path cells in a file of a few hundred bytes.
  save_run_view(file_, 9, kGrid, a_view());
  CheckedFile f = load_checked_file(file_.string(), "curio-session-view", 1, 1 << 20);
  for (int b = 0; b < 4; ++b) f.payload[static_cast<std::size_t>(b)] = 0xff;
  save_checked_file(file_.string(), f);
  try {
    load_run_view(file_, 9, kGrid, 4);
    ADD_FAILURE() << "accepted a count of 2^32 - 1";
  } catch (const DataFileError& e) {
    EXPECT_NE(std::string(e.what()).find("exceeds what is left of the payload"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace curio::server
