// Matching learned topics to reference classes (Hungarian method on their
// co-occurrence counts), so a labelled map can be coloured like its ground
// truth. Topic numbers are arbitrary; this makes them comparable by eye.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace curio {

// assignment[t] = the class matched to topic t, or -1 when there are more
// topics than classes and t was left over. Maximises the total overlap.
// Pairs where either label equals `ignore` are skipped.
std::vector<int> align_topics(std::span<const std::uint16_t> topics, int num_topics,
                              std::span<const std::uint16_t> classes, int num_classes,
                              std::uint32_t ignore = 0xFFFF);

// Maximum-weight assignment on a rows × cols weight matrix (row-major); returns
// for each row its column, or -1. Exposed for testing.
std::vector<int> max_weight_assignment(const std::vector<double>& weight, int rows, int cols);

}  // namespace curio
