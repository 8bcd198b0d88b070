#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <string>

#include "sim/experiment.h"
#include "sim/workers.h"

namespace sim {
using nlohmann::json;


Child fork_child(const std::function<std::string()>& body) {
  int p[2];
  if (::pipe(p) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    WorkerSignals::in_worker();
    ::close(p[0]);
    const std::string out = body();
    size_t done = 0;
    while (done < out.size()) {
      const ssize_t n = ::write(p[1], out.data() + done, out.size() - done);
      if (n <= 0) ::_exit(1);
      done += size_t(n);
    }
    ::_exit(0);
  }
  ::close(p[1]);
  WorkerSignals::add(pid);
  return {pid, p[0]};
}

std::string reap_child(const Child& c, int& status) {
  std::string text;
  char buf[65536];
  ssize_t n;
  while ((n = ::read(c.fd, buf, sizeof buf)) > 0 || (n < 0 && errno == EINTR))
    if (n > 0) text.append(buf, size_t(n));
  ::close(c.fd);
  status = 0;
  while (::waitpid(c.pid, &status, 0) < 0 && errno == EINTR) {
  }
  WorkerSignals::remove(c.pid);
  return text;
}

std::vector<json> in_children(const std::vector<std::function<json()>>& jobs) {
  std::vector<Child> children;
  const WorkerSignals guard;  // SIGTERM/SIGINT: the children are killed and reaped, then Interrupted
  for (const auto& job : jobs) {
    if (WorkerSignals::received()) break;
    children.push_back(fork_child([&job] {
      try {
        return job().dump();
      } catch (const sw::InputError& x) {
        return json{{"input_error", x.what()}}.dump();
      } catch (const SimulationFault& x) {
        return json{{"fault", x.what()}}.dump();
      } catch (const std::exception& x) {
        return json{{"error", x.what()}}.dump();
      }
    }));
  }
  std::vector<json> answers;
  for (const Child& c : children) {
    int status;
    const std::string text = reap_child(c, status);
    answers.push_back(text.empty() ? json{{"error", "a simulation process died"}} : json::parse(text));
  }
  WorkerSignals::check();
  for (const json& a : answers) {
    if (a.contains("input_error")) throw sw::InputError(a["input_error"].get<std::string>());
    if (a.contains("fault")) throw SimulationFault(a["fault"].get<std::string>());
    if (a.contains("error")) throw std::runtime_error(a["error"].get<std::string>());
  }
  return answers;
}

std::vector<RunResult> run_isolated(const std::vector<Experiment>& experiments, const RunOptions& o) {
  std::vector<std::function<json()>> jobs;
  for (const Experiment& e : experiments)
    jobs.push_back([&e, &o] {
      const RunResult r = run_experiment(e, o);
      return json{{"summary", r.summary}, {"host", r.host}};
    });
  std::vector<RunResult> results;
  for (const json& a : in_children(jobs)) {
    results.push_back({a["summary"], a["host"]});
  }
  return results;
}

}  // namespace sim
