#include "server/sessions/run_view_file.h"

#include <algorithm>
#include <string>

#include "core/io/checked_file.h"
#include "server/sessions/live_view.h"

namespace curio::server {
namespace {

constexpr const char* kRunViewKind = "curio-session-view";
constexpr int kRunViewVersion = 1;
// Far above any real view (a 100 MP map at its smallest cells has ~400k of them), and checked before it is read.
constexpr std::size_t kMaxRunViewBytes = std::size_t{1} << 30;

// Cells are written as ids and read back checked against the grid, so every
// coordinate a restored view holds is on the map.
class ViewWriter {
 public:
  explicit ViewWriter(const CellGrid& grid) : grid_(grid) {}
  std::vector<unsigned char> bytes;

  void cell(CellCoord c) { append_u32(bytes, grid_.id(c)); }
  void agreement(const std::optional<Agreement>& a) {
    bytes.push_back(a ? 1 : 0);
    if (!a) return;
    append_f64(bytes, a->mi_bits);
    append_f64(bytes, a->nmi);
  }
  void doubles(const std::vector<double>& v) {
    append_u32(bytes, static_cast<std::uint32_t>(v.size()));
    for (double x : v) append_f64(bytes, x);
  }
  void texts(const std::vector<std::string>& v) {
    append_u32(bytes, static_cast<std::uint32_t>(v.size()));
    for (const std::string& t : v) append_text(bytes, t);
  }
  void step(const StepView& s) {
    const StepRecord& r = s.record;
    append_u64(bytes, r.step);
    append_u32(bytes, r.cell);
    bytes.push_back(r.revisit ? 1 : 0);
    append_u64(bytes, r.words);
    append_u32(bytes, static_cast<std::uint32_t>(r.labels.size()));
    for (TopicLabel z : r.labels) append_u16(bytes, z);
    append_u32(bytes, static_cast<std::uint32_t>(r.candidates.size()));
    for (const CandidateScore& c : r.candidates) {
      append_u32(bytes, c.cell);
      append_f64(bytes, c.weight);
      append_f64(bytes, c.perplexity);
      append_f64(bytes, c.repulsion);
    }
    append_u32(bytes, r.next);
    doubles(r.topic_weights);
    append_f64(bytes, r.path_word_perplexity);
    append_u64(bytes, r.refinement_tokens);
    append_f64(bytes, r.refine_seconds);
    append_f64(bytes, r.plan_seconds);
    doubles(s.word_perplexity);
    doubles(s.topic_perplexity);
    agreement(s.online_vs_truth);
    texts(s.topic_colours);
    append_u64(bytes, s.late_steps);
  }

 private:
  const CellGrid& grid_;
};

class ViewReader {
 public:
  ViewReader(const std::vector<unsigned char>& payload, const CellGrid& grid) : in(payload, kRunViewKind), grid_(grid) {}
  PayloadReader in;

  CellId cell_id() {
    const CellId c = in.u32();
    if (c >= grid_.num_cells())
      in.fail("cell " + std::to_string(c) + " is outside the " + std::to_string(grid_.cols()) + "x" +
              std::to_string(grid_.rows()) + " grid");
    return c;
  }
  CellCoord cell() { return grid_.coord(cell_id()); }
  std::optional<Agreement> agreement() {
    if (in.u8() == 0) return std::nullopt;
    Agreement a;
    a.mi_bits = in.f64();
    a.nmi = in.f64();
    return a;
  }
  std::vector<double> doubles() {
    std::vector<double> v(in.count(8));
    for (double& x : v) x = in.f64();
    return v;
  }
  std::vector<std::string> texts() {
    std::vector<std::string> v(in.count(4));
    for (std::string& t : v) t = in.text();
    return v;
  }
  StepView step() {
    StepView s;
    StepRecord& r = s.record;
    r.step = in.u64();
    r.cell = cell_id();
    r.revisit = in.u8() != 0;
    r.words = in.u64();
    r.labels.resize(in.count(2));
    for (TopicLabel& z : r.labels) z = in.u16();
    r.candidates.resize(in.count(28));
    for (CandidateScore& c : r.candidates) {
      c.cell = cell_id();
      c.weight = in.f64();
      c.perplexity = in.f64();
      c.repulsion = in.f64();
    }
    r.next = cell_id();
    r.topic_weights = doubles();
    r.path_word_perplexity = in.f64();
    r.refinement_tokens = in.u64();
    r.refine_seconds = in.f64();
    r.plan_seconds = in.f64();
    s.word_perplexity = doubles();
    s.topic_perplexity = doubles();
    s.online_vs_truth = agreement();
    s.topic_colours = texts();
    s.late_steps = in.u64();
    return s;
  }

 private:
  const CellGrid& grid_;
};

// A hash map's keys in order, so one view always makes the same bytes.
template <typename Map>
std::vector<CellId> sorted_cells(const Map& map) {
  std::vector<CellId> cells;
  for (const auto& entry : map) cells.push_back(entry.first);
  std::sort(cells.begin(), cells.end());
  return cells;
}

}  // namespace

std::filesystem::path run_view_file(const std::filesystem::path& results_dir) { return results_dir / "view.curio"; }

void save_run_view(const std::filesystem::path& file, std::int64_t session, const CellGrid& grid, const RunView& view) {
  ViewWriter w(grid);
  append_u32(w.bytes, static_cast<std::uint32_t>(view.path.size()));
  for (CellId c : view.path) append_u32(w.bytes, c);
  append_u32(w.bytes, static_cast<std::uint32_t>(view.history.size()));
  for (const HistoryPoint& h : view.history) {
    append_u64(w.bytes, h.step);
    w.cell(h.cell);
    append_f64(w.bytes, h.path_word_perplexity);
    w.agreement(h.online_vs_truth);
  }
  append_u32(w.bytes, static_cast<std::uint32_t>(view.seen.size()));
  for (CellId c : sorted_cells(view.seen)) {
    const SeenCell& s = view.seen.at(c);
    append_u32(w.bytes, c);
    append_u64(w.bytes, s.step);
    append_f64(w.bytes, s.planner);
    append_f64(w.bytes, s.word);
    append_f64(w.bytes, s.topic);
  }
  append_u32(w.bytes, static_cast<std::uint32_t>(view.cell_topics.size()));
  for (CellId c : sorted_cells(view.cell_topics)) {
    const auto& counts = view.cell_topics.at(c);
    append_u32(w.bytes, c);
    append_u32(w.bytes, static_cast<std::uint32_t>(counts.size()));
    for (std::uint32_t n : counts) append_u32(w.bytes, n);
  }
  w.texts(view.topic_colours);
  append_text(w.bytes, view.label_grid);
  w.bytes.push_back(view.last_step ? 1 : 0);
  if (view.last_step) w.step(*view.last_step);

  CheckedFile f;
  f.kind = kRunViewKind;
  f.version = kRunViewVersion;
  f.fields = {{"session", std::to_string(session)},
              {"steps", std::to_string(view.path.size())},
              {"cols", std::to_string(grid.cols())},
              {"rows", std::to_string(grid.rows())},
              {"late_steps", std::to_string(view.late_steps)},
              {"has_truth", view.has_truth ? "1" : "0"}};
  f.payload = std::move(w.bytes);
  save_checked_file(file.string(), f);
}

RunView load_run_view(const std::filesystem::path& file, std::int64_t session, const CellGrid& grid, std::size_t steps) {
  try {
    const CheckedFile f = load_checked_file(file.string(), kRunViewKind, kRunViewVersion, kMaxRunViewBytes);
    if (f.integer_field("session", 0, 1LL << 62) != session || f.integer_field("cols", 0, 1 << 30) != grid.cols() ||
        f.integer_field("rows", 0, 1 << 30) != grid.rows() ||
        f.integer_field("steps", 0, 1LL << 40) != static_cast<long long>(steps))
      throw DataFileError("the view of another session, grid or length (expected session " + std::to_string(session) +
                          ", " + std::to_string(grid.cols()) + "x" + std::to_string(grid.rows()) + " cells, " +
                          std::to_string(steps) + " steps)");
    RunView view;
    view.late_steps = static_cast<std::uint64_t>(f.integer_field("late_steps", 0, 1LL << 62));
    view.has_truth = f.integer_field("has_truth", 0, 1) == 1;
    ViewReader r(f.payload, grid);
    view.path.resize(r.in.count(4));
    for (CellId& c : view.path) c = r.cell_id();
    view.history.resize(r.in.count(21));
    for (HistoryPoint& h : view.history) {
      h.step = r.in.u64();
      h.cell = r.cell();
      h.path_word_perplexity = r.in.f64();
      h.online_vs_truth = r.agreement();
    }
    for (std::size_t n = r.in.count(36); n > 0; --n) {
      const CellId c = r.cell_id();
      SeenCell s;
      s.cell = grid.coord(c);
      s.step = r.in.u64();
      s.planner = r.in.f64();
      s.word = r.in.f64();
      s.topic = r.in.f64();
      view.seen[c] = s;
    }
    for (std::size_t n = r.in.count(8); n > 0; --n) {
      const CellId c = r.cell_id();
      std::vector<std::uint32_t> counts(r.in.count(4));
      for (std::uint32_t& k : counts) k = r.in.u32();
      view.cell_topics[c] = std::move(counts);
    }
    view.topic_colours = r.texts();
    view.label_grid = r.in.text();
    if (r.in.u8() != 0) view.last_step = r.step();
    if (!r.in.at_end()) r.in.fail("bytes after the last record (corrupt)");
    if (view.path.size() != steps || view.history.size() != steps || view.last_step.has_value() != (steps > 0))
      r.in.fail("the path, history and last step do not agree on " + std::to_string(steps) + " steps");
    if (!view.label_grid.empty() && view.label_grid.size() != kLabelGridHeaderBytes + 2 * grid.num_cells())
      r.in.fail("a label grid of " + std::to_string(view.label_grid.size()) + " bytes for " +
                std::to_string(grid.num_cells()) + " cells");
    return view;
  } catch (const DataFileError& e) {
    throw DataFileError(file.string() + ": " + e.what());
  }
}

}  // namespace curio::server
