// Experiments' durable records in the data folder's database: the request
// (every parameter, as checked), the state, the times, and each finished job's
// rows of the runs table. Budget-mode runs are reproducible, so that is enough to
// resume an experiment after a restart: finished jobs are kept, the rest rerun.
// The result files live in experiments/<id>/; a start removes the folders and
// job rows of experiments that no longer exist.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/params/parameter.h"
#include "server/store/data_folder.h"
#include "server/store/database.h"

namespace curio::server {

struct ExperimentRecord {
  std::int64_t id = 0;
  params::RawValue request;  // as stored, to be checked again by whoever resumes it
  std::string state, error;
  std::string created_at, started_at, finished_at;  // ISO 8601 UTC, "" if not yet
  std::map<std::size_t, std::string> jobs;          // job index → its rows of runs.csv (no header)
};

class ExperimentStore {
 public:
  ExperimentStore(Database& db, DataFolder folder);
  ExperimentStore(const ExperimentStore&) = delete;
  ExperimentStore& operator=(const ExperimentStore&) = delete;

  // The checked request: its lists, and its run parameters (with restarts and the sweep's seed).
  struct Request {
    std::vector<std::int64_t> map_ids;
    std::vector<std::string> planners;
    std::vector<int> lengths;
    params::Values values;
  };
  std::int64_t insert(const Request& request, const std::string& state, const std::string& created_at);
  void update(std::int64_t id, const std::string& state, const std::string& error, const std::string& started_at,
              const std::string& finished_at);
  // A finished job's rows; a job stored twice keeps its first rows (they are the same).
  void add_job(std::int64_t id, std::size_t job, const std::string& rows);
  void remove(std::int64_t id);  // the record and its jobs
  std::vector<ExperimentRecord> list() const;
  std::filesystem::path folder(std::int64_t id) const { return folder_.experiments() / std::to_string(id); }

 private:
  Database& db_;
  DataFolder folder_;
};

}  // namespace curio::server
