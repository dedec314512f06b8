#include "core/words/cell_words.h"

#include <gtest/gtest.h>

namespace curio {
namespace {

TEST(CellWords, GroupsWordsByCellKeepingOrder) {
  const CellGrid grid(8, 4, 4);  // 2 × 1 cells
  const std::vector<Word> words = {{3, 5, 1}, {1, 0, 0}, {2, 7, 3}, {0, 3, 3}};
  const CellWords cw(grid, words, 4);
  ASSERT_EQ(cw.num_words(), 4u);
  EXPECT_EQ(cw.count(0), 2u);
  EXPECT_EQ(cw.count(1), 2u);
  EXPECT_EQ(std::vector<VocabId>(cw.vocab_of(0).begin(), cw.vocab_of(0).end()), (std::vector<VocabId>{1, 0}));
  EXPECT_EQ(std::vector<VocabId>(cw.vocab_of(1).begin(), cw.vocab_of(1).end()), (std::vector<VocabId>{3, 2}));
  EXPECT_EQ(cw.x(cw.begin(1)), 5);
  EXPECT_EQ(cw.y(cw.begin(1) + 1), 3);
}

TEST(CellWords, RejectsWordsOutsideTheMapOrVocabulary) {
  const CellGrid grid(8, 8, 4);
  EXPECT_THROW(CellWords(grid, std::vector<Word>{{0, 8, 0}}, 2), std::invalid_argument);
  EXPECT_THROW(CellWords(grid, std::vector<Word>{{0, -1, 0}}, 2), std::invalid_argument);
  EXPECT_THROW(CellWords(grid, std::vector<Word>{{2, 0, 0}}, 2), std::invalid_argument);
  EXPECT_THROW(CellWords(grid, std::vector<Word>{}, 0), std::invalid_argument);
}

TEST(CellWords, EmptyCellsHaveNoWords) {
  const CellGrid grid(8, 8, 4);
  const CellWords cw(grid, std::vector<Word>{{1, 6, 6}}, 2);
  EXPECT_EQ(cw.count(0), 0u);
  EXPECT_EQ(cw.count(3), 1u);
  EXPECT_TRUE(cw.vocab_of(0).empty());
}

}  // namespace
}  // namespace curio
