// What `curio remote` prints for a person: tables (text, CSV), the aggregate
// and runs tables, one-line records, and when a followed run has settled
// (tools/curio/remote/table_text, result_tables, record_text, follow).
#include <gtest/gtest.h>

#include "json/parameters_json.h"
#include "tools/curio/remote/exit_codes.h"
#include "tools/curio/remote/follow.h"
#include "tools/curio/remote/record_text.h"
#include "tools/curio/remote/remote_output.h"
#include "tools/curio/remote/result_tables.h"

namespace curio::cli::remote {
namespace {

using nlohmann::json;

TEST(TableTextTest, AlignsColumnsNumbersToTheRight) {
  const Table t{{"id", "name", "mi"}, {{"1", "fields", "0.412 ± 0.031"}, {"12", "é", "-"}}};
  EXPECT_EQ(text_table(t),
            "id  name    mi\n"
            " 1  fields  0.412 ± 0.031\n"
            "12  é       -\n");
  const Table numbers{{"length", "n"}, {{"20", "3"}, {"320", "-"}}};
  EXPECT_EQ(text_table(numbers), "length  n\n    20  3\n   320  -\n");
}

TEST(TableTextTest, CsvQuotesOnlyWhatNeedsIt) {
  const Table t{{"map", "note"}, {{"a,b", "say \"hi\""}, {"plain", "two\nlines"}}};
  EXPECT_EQ(csv_table(t), "map,note\n\"a,b\",\"say \"\"hi\"\"\"\nplain,\"two\nlines\"\n");
}

TEST(TableTextTest, FormatFlagsMustAgree) {
  RemoteOptions o;
  TableChoice c;
  EXPECT_EQ(table_format(o, c), TableFormat::kText);
  c.csv = true;
  EXPECT_EQ(table_format(o, c), TableFormat::kCsv);
  o.json = true;
  EXPECT_THROW(table_format(o, c), UsageError);
  c.csv = false;
  EXPECT_EQ(table_format(o, c), TableFormat::kJson);
  c.format = "csv";
  EXPECT_THROW(table_format(o, c), UsageError);
  o.json = false;
  EXPECT_EQ(table_format(o, c), TableFormat::kCsv);
  EXPECT_THROW(parse_table_format("xml"), UsageError);
}

const json kAggregate = json::parse(R"({
  "metrics": ["mi_truth_words", "nmi_truth_words", "mi_batch_words"],
  "rows": [
    {"map": "fields", "planner": "random-walk", "length": 20,
     "metrics": {"mi_truth_words": {"mean": 0.41234, "sd": 0.0312, "n": 3},
                 "nmi_truth_words": {"mean": 0.2, "sd": null, "n": 1},
                 "mi_batch_words": {"mean": null, "sd": null, "n": 0}}},
    {"map": "fields", "planner": "topic-perplexity", "length": 320,
     "metrics": {"mi_truth_words": {"mean": 1.5, "sd": 0.25, "n": 3},
                 "nmi_truth_words": {"mean": 0.75, "sd": 0.125, "n": 3},
                 "mi_batch_words": {"mean": 2.0, "sd": 0.5, "n": 3}}}]})");

TEST(ResultTablesTest, TheAggregateShowsMeanAndSdPerMetric) {
  const Table t = aggregate_table(kAggregate, {"mi_truth_words", "mi_batch_words"});
  EXPECT_EQ(t.columns, (std::vector<std::string>{"map", "planner", "length", "n", "mi_truth_words", "mi_batch_words"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0], (std::vector<std::string>{"fields", "random-walk", "20", "3", "0.412 ± 0.031", "-"}));
  EXPECT_EQ(t.rows[1], (std::vector<std::string>{"fields", "topic-perplexity", "320", "3", "1.500 ± 0.250", "2.000 ± 0.500"}));
  // Every metric when none is named; an sd of null (n < 2) shows the mean alone.
  const Table all = aggregate_table(kAggregate, {});
  EXPECT_EQ(all.columns.size(), 7u);
  EXPECT_EQ(all.rows[0][5], "0.200");
}

TEST(ResultTablesTest, AnUnknownMetricNamesTheKnownOnes) {
  try {
    aggregate_table(kAggregate, {"mi_truth_cells"});
    FAIL() << "accepted an unknown metric";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("no metric 'mi_truth_cells'; it has mi_truth_words, nmi_truth_words"),
              std::string::npos);
  }
}

TEST(ResultTablesTest, TheRunsTableKeepsTheServersColumns) {
  const json runs = json::parse(R"({"columns": ["job", "map", "mi_truth_words"],
    "rows": [{"job": 0, "map": "fields", "mi_truth_words": 0.1234567}, {"job": 1, "map": "fields", "mi_truth_words": null}]})");
  const Table t = runs_table(runs);
  EXPECT_EQ(t.columns, (std::vector<std::string>{"job", "map", "mi_truth_words"}));
  EXPECT_EQ(t.rows[0], (std::vector<std::string>{"0", "fields", "0.123457"}));
  EXPECT_EQ(t.rows[1][2], "-");
}

TEST(RecordTextTest, OneLinePerRecord) {
  const json session = json::parse(R"({"id": 5, "map_id": 3, "state": "running", "steps_done": 12, "actions": ["pause", "stop"],
    "error": "", "results_ready": false, "params": {"planner": "topic-perplexity", "steps": 80, "seed": 1}})");
  EXPECT_EQ(session_line(session), "session 5 on map 3: running, 12/80 steps, topic-perplexity, seed 1 (actions: pause, stop)");
  const json failed = json::parse(R"({"id": 6, "map_id": 3, "state": "failed", "steps_done": 2, "error": "out of memory",
    "params": {"planner": "random-walk", "steps": 9, "seed": 2}})");
  EXPECT_EQ(session_line(failed), "session 6 on map 3: failed, 2/9 steps, random-walk, seed 2; error: out of memory");

  const json map = json::parse(R"({"id": 3, "name": "fields.png", "width": 1024, "height": 768, "format": "PNG",
    "status": "extracting", "progress": 0.25, "has_labels": true})");
  EXPECT_EQ(map_line(map), "map 3 'fields.png': 1024x768 PNG, extracting (25%), with labels");

  const json experiment = json::parse(R"({"id": 2, "state": "running", "progress": {"jobs_done": 14, "jobs_total": 80},
    "eta_s": 170, "actions": ["cancel"], "error": ""})");
  EXPECT_EQ(experiment_line(experiment), "experiment 2: running, 14/80 jobs, about 3 min left (actions: cancel)");
  // A field a server leaves out prints as "-", never aborts.
  EXPECT_EQ(session_line(json::object()), "session - on map -: -, -/- steps, -, seed -");
}

TEST(RecordTextTest, ParametersAsTheyWereSet) {
  const json session = json::parse(R"({"id": 1, "params": {"alpha": 0.1, "K": 4, "planner": "word-surprise",
    "start": [3, 4], "planner_params": {"gamma": 2.5, "momentum": 0}}})");
  const std::string text = session_text(session);
  EXPECT_NE(text.find("parameters: K=4 alpha=0.1 planner=word-surprise gamma=2.5 momentum=0 start=3,4\n"),
            std::string::npos) << text;
}

TEST(RecordTextTest, CellsOfEveryJsonKind) {
  EXPECT_EQ(cell_text(json(nullptr)), "-");
  EXPECT_EQ(cell_text(json(true)), "yes");
  EXPECT_EQ(cell_text(json(42)), "42");
  EXPECT_EQ(cell_text(json(2.0)), "2.000");  // a fraction stays one, for aligned columns
  EXPECT_EQ(cell_text(json(0.123456)), "0.123");
  EXPECT_EQ(cell_text(json(0.123456), 5), "0.12346");
  EXPECT_EQ(cell_text(json("text")), "text");
}

TEST(FollowTest, WhenARunHasSettled) {
  EXPECT_FALSE(session_settled(json::parse(R"({"state": "running", "steps_done": 3})")));
  EXPECT_FALSE(session_settled(json::parse(R"({"state": "finished", "steps_done": 3, "results_ready": false})")));
  EXPECT_TRUE(session_settled(json::parse(R"({"state": "finished", "steps_done": 3, "results_ready": true})")));
  EXPECT_TRUE(session_settled(json::parse(R"({"state": "finished", "steps_done": 3, "results_error": "disk"})")));
  EXPECT_TRUE(session_settled(json::parse(R"({"state": "finished", "steps_done": 0})")));  // stopped before a step
  EXPECT_TRUE(session_settled(json::parse(R"({"state": "failed", "steps_done": 1})")));
  EXPECT_FALSE(session_settled(json::parse(R"({"state": "paused", "steps_done": 1})")));
  EXPECT_FALSE(experiment_settled(json::parse(R"({"state": "finished", "results_ready": false})")));
  EXPECT_TRUE(experiment_settled(json::parse(R"({"state": "finished", "results_ready": true})")));
  EXPECT_TRUE(experiment_settled(json::parse(R"({"state": "cancelled"})")));
  EXPECT_FALSE(experiment_settled(json::parse(R"({"state": "queued"})")));
  EXPECT_TRUE(map_settled(json::parse(R"({"status": "failed"})")));
  EXPECT_FALSE(map_settled(json::parse(R"({"status": "extracting"})")));
}

TEST(FollowTest, ADeadlinePassesAsADeadlinePassedError) {
  const Deadline soon(0.001);
  while (!soon.passed()) {
  }
  try {
    soon.fail("waiting for session 3");
  } catch (const DeadlinePassed& e) {
    EXPECT_EQ(std::string(e.what()), "--timeout 0.001 s passed while waiting for session 3");
    EXPECT_EQ(exit_code_of(e), ExitCode::kTimeout);
  }
  EXPECT_FALSE(Deadline(std::nullopt).passed());
}

TEST(RawJsonTest, IsTheInverseOfRawValue) {
  const json body = json::parse(R"({"steps": 12, "alpha": 0.5, "planner": "random-walk", "start": [1, 2],
    "planner_params": {"gamma": 2}, "autostart": false, "none": null})");
  EXPECT_EQ(curio::json::raw_json(curio::json::raw_value(body)), body);
}

}  // namespace
}  // namespace curio::cli::remote
