// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/sweep/mpi.hpp"

#include <fmt/format.h>
#include <mpi.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <thread>

namespace railnoise::sweep::mpi {

namespace {

constexpr int kReport = 1;  // worker -> manager: JSON {"index": -1} (ready) or a point's outcome
constexpr int kAssign = 2;  // manager -> worker: int64 point index, -1 = stop
bool workers_released = false;

std::string outcome_json(const PointOutcome* o) {
  nlohmann::json j;
  j["index"] = o ? static_cast<std::int64_t>(o->index) : -1;
  if (o) {
    j["id"] = o->id;
    j["failed"] = o->status == PointOutcome::Status::failed;
    j["error"] = o->error;
    j["wall_time_s"] = o->wall_time_s;
    j["warnings"] = o->warnings;
  }
  return j.dump();
}

std::optional<PointOutcome> parse_outcome(const std::string& text) {
  const auto j = nlohmann::json::parse(text);
  if (j.at("index").get<std::int64_t>() < 0) return std::nullopt;
  PointOutcome o;
  o.index = j.at("index").get<std::size_t>();
  o.id = j.at("id").get<std::string>();
  o.status = j.at("failed").get<bool>() ? PointOutcome::Status::failed : PointOutcome::Status::ran;
  o.error = j.at("error").get<std::string>();
  o.wall_time_s = j.at("wall_time_s").get<double>();
  o.warnings = j.at("warnings").get<std::vector<std::string>>();
  return o;
}

// The next report from any worker: polled every 2 ms so that this rank's own point keeps its core.
std::pair<int, std::string> receive_report() {
  MPI_Status st;
  for (int flag = 0;;) {
    MPI_Iprobe(MPI_ANY_SOURCE, kReport, MPI_COMM_WORLD, &flag, &st);
    if (flag) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  int n = 0;
  MPI_Get_count(&st, MPI_CHAR, &n);
  std::string text(static_cast<std::size_t>(n), '\0');
  MPI_Recv(text.data(), n, MPI_CHAR, st.MPI_SOURCE, kReport, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return {st.MPI_SOURCE, text};
}

void assign(int rank, std::int64_t index) { MPI_Send(&index, 1, MPI_INT64_T, rank, kAssign, MPI_COMM_WORLD); }

// The points not yet handed out, taken by the manager's own thread and by the workers.
class Queue {
 public:
  explicit Queue(const std::vector<std::size_t>& todo) : todo_(todo) {}
  std::optional<std::size_t> take() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (next_ >= todo_.size()) return std::nullopt;
    return todo_[next_++];
  }

 private:
  std::mutex mutex_;
  const std::vector<std::size_t>& todo_;
  std::size_t next_ = 0;
};

}  // namespace

bool launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

Session::Session(int& argc, char**& argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() { MPI_Finalize(); }

Scheduler manager(const Session& s, const std::function<void(const std::string&)>& message) {
  return [&s, message](const std::vector<std::size_t>& todo, const PointWork& work) {
    Queue queue(todo);
    std::vector<PointOutcome> out;
    std::mutex out_mutex;
    std::thread local([&] {
      while (const auto i = queue.take()) {
        PointOutcome o = work(*i);
        std::lock_guard<std::mutex> lock(out_mutex);
        out.push_back(std::move(o));
      }
    });
    for (int active = s.size() - 1; active > 0;) {
      const auto [rank, text] = receive_report();
      if (auto o = parse_outcome(text)) {
        if (message)
          message(o->status == PointOutcome::Status::failed ? fmt::format("sweep: {} failed on rank {}: {}", o->id, rank, o->error)
                                                           : fmt::format("sweep: {} done on rank {} in {:.2f} s", o->id, rank, o->wall_time_s));
        std::lock_guard<std::mutex> lock(out_mutex);
        out.push_back(std::move(*o));
      }
      const auto next = queue.take();
      assign(rank, next ? static_cast<std::int64_t>(*next) : -1);
      if (!next) --active;
    }
    workers_released = true;
    local.join();
    return out;
  };
}

void release_workers(const Session& s) {
  if (workers_released) return;
  for (int active = s.size() - 1; active > 0; --active) assign(receive_report().first, -1);
  workers_released = true;
}

void worker(const Session&, const Study& study, const std::vector<Point>& points, const std::string& dir) {
  std::optional<PointOutcome> last;
  for (;;) {
    const std::string report = outcome_json(last ? &*last : nullptr);
    MPI_Send(report.data(), static_cast<int>(report.size()), MPI_CHAR, 0, kReport, MPI_COMM_WORLD);
    std::int64_t index = -1;
    MPI_Recv(&index, 1, MPI_INT64_T, 0, kAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index < 0 || static_cast<std::size_t>(index) >= points.size()) return;
    const Point& p = points[static_cast<std::size_t>(index)];
    last = PointOutcome{p.index, p.id, PointOutcome::Status::failed, "", 0, {}};
    try {
      last = run_point(study, p, dir);
    } catch (const std::exception& e) {
      last->error = fmt::format("{} ({}): {}", p.id, p.describe(), e.what());
    }
  }
}

}  // namespace railnoise::sweep::mpi
