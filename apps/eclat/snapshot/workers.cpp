#include "snapshot/workers.hpp"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <mutex>
#include <thread>

namespace eclat::cli {

volatile std::sig_atomic_t g_snapshot_interrupted = 0;

namespace {
void on_interrupt(int) { g_snapshot_interrupted = 1; }

// At most this many cases per worker at once: one drawing, one being encoded and compared.
constexpr std::size_t kInFlight = 2;

// Runner → worker, one per case (12 bytes: below PIPE_BUF, so each write and read is whole).
// `last_of_subject`: no case still pending draws this subject, so the worker's scene cache lets
// it go once drawn; without that, a suite of distinct files kept every scene up to --cache-mib
// (issue 16's long-run growth: +80 % peak RSS over 100 cases, bench/README.md).
// `prefetch`: a case of the subject the runner means to hand this worker once its current
// subject runs out (kNoPrefetch: none), so the worker loads that file while it draws this one.
constexpr std::uint32_t kNoPrefetch = 0xffffffffu;
struct CaseCommand {
    std::uint32_t index = 0;
    std::uint32_t last_of_subject = 0;
    std::uint32_t prefetch = kNoPrefetch;
};

bool write_all(int fd, const void* data, std::size_t size) {
    const char* p = static_cast<const char*>(data);
    while (size > 0) {
        ssize_t n = ::write(fd, p, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

// The finishing half of each case on a thread of its own, so PNG encoding and comparison
// overlap the next render; results leave in the order the cases came.
class Finisher {
public:
    Finisher(const CaseRunner& runner, int result_fd) : runner_(runner), fd_(result_fd), thread_([this] { loop(); }) {}
    ~Finisher() {
        {
            std::lock_guard lock(mutex_);
            done_ = true;
        }
        ready_.notify_one();
        thread_.join();
    }
    void push(std::uint32_t index, RenderedCase rendered) {
        {
            std::lock_guard lock(mutex_);
            queue_.emplace_back(index, std::move(rendered));
        }
        ready_.notify_one();
    }

private:
    void loop() {
        for (;;) {
            std::unique_lock lock(mutex_);
            ready_.wait(lock, [&] { return done_ || !queue_.empty(); });
            if (queue_.empty()) return;
            auto [index, rendered] = std::move(queue_.front());
            queue_.pop_front();
            lock.unlock();
            CaseResult result = runner_.finish(std::move(rendered));
            std::string line = Json{{"index", index}, {"result", result.to_json()}}.dump() + "\n";
            write_all(fd_, line.data(), line.size());
        }
    }
    const CaseRunner& runner_;
    int fd_;
    std::mutex mutex_;
    std::condition_variable ready_;
    std::deque<std::pair<std::uint32_t, RenderedCase>> queue_;
    bool done_ = false;
    std::thread thread_;
};

[[noreturn]] void worker_main(int cmd_fd, int result_fd, const std::vector<SnapshotCase>& cases, const RunSettings& settings) {
    ::dup2(STDERR_FILENO, STDOUT_FILENO);  // stdout belongs to the runner (--json)
    {
        CaseRunner runner(settings);
        Finisher finisher(runner, result_fd);
        while (!g_snapshot_interrupted) {
            CaseCommand command;
            ssize_t n = ::read(cmd_fd, &command, sizeof command);
            if (n < 0 && errno == EINTR) continue;
            if (n != static_cast<ssize_t>(sizeof command) || command.index >= cases.size()) break;
            const SnapshotCase& c = cases[command.index];
            const bool ahead = command.prefetch < cases.size();
            RenderedCase rendered = runner.render(c, command.last_of_subject != 0,
                                                  ahead ? cases[command.prefetch].subject : std::filesystem::path());
            if (command.last_of_subject) runner.release_subject(c.subject);
            finisher.push(command.index, std::move(rendered));
        }
    }
    ::_exit(0);
}

struct Worker {
    pid_t pid = -1;
    int cmd_fd = -1;     // runner → worker: case indices
    int result_fd = -1;  // worker → runner: JSON lines
    std::deque<std::size_t> in_flight;
    std::string buffer;
    std::string last_subject;
    std::string prefetch_subject;  // the subject it was told to load ahead ("" for none)
};

void close_fd(int& fd) {
    if (fd >= 0) ::close(fd);
    fd = -1;
}
}  // namespace

void install_interrupt_handlers() {
    struct sigaction sa {};
    sa.sa_handler = on_interrupt;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;  // no SA_RESTART: a blocked read or poll returns and sees the flag
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    std::signal(SIGPIPE, SIG_IGN);  // a dead worker's pipe answers EPIPE, not a signal
}

std::vector<CaseResult> run_in_workers(const std::vector<SnapshotCase>& cases, const RunSettings& settings, int jobs,
                                       const std::function<void(const CaseResult&)>& on_result, bool& interrupted) {
    std::vector<CaseResult> results(cases.size());
    std::vector<bool> have(cases.size(), false), suspect(cases.size(), false);
    std::deque<std::size_t> pending;
    for (std::size_t i = 0; i < cases.size(); ++i) pending.push_back(i);
    std::size_t received = 0;
    std::vector<Worker> workers;

    auto spawn = [&]() -> bool {
        int cmd[2], res[2];
        if (::pipe(cmd) != 0) return false;
        if (::pipe(res) != 0) {
            ::close(cmd[0]);
            ::close(cmd[1]);
            return false;
        }
        std::fflush(stdout);
        std::fflush(stderr);
        pid_t pid = ::fork();
        if (pid < 0) {
            for (int fd : {cmd[0], cmd[1], res[0], res[1]}) ::close(fd);
            return false;
        }
        if (pid == 0) {
            // Another worker's pipe ends held here would keep its EOF from ever arriving.
            for (Worker& w : workers) {
                close_fd(w.cmd_fd);
                close_fd(w.result_fd);
            }
            ::close(cmd[1]);
            ::close(res[0]);
            worker_main(cmd[0], res[1], cases, settings);
        }
        ::close(cmd[0]);
        ::close(res[1]);
        Worker w;
        w.pid = pid;
        w.cmd_fd = cmd[1];
        w.result_fd = res[0];
        workers.push_back(std::move(w));
        return true;
    };
    auto finish_case = [&](std::size_t index, CaseResult result) {
        if (have[index]) return;
        results[index] = std::move(result);
        have[index] = true;
        ++received;
        on_result(results[index]);
    };
    // A subject another worker draws or loads ahead: a worker that needs a new subject takes
    // another one if it can, so two workers do not decode one file.
    auto claimed_by_other = [&](const Worker& self, const std::string& subject) {
        return std::any_of(workers.begin(), workers.end(), [&](const Worker& w) {
            return &w != &self && w.cmd_fd >= 0 && (w.last_subject == subject || w.prefetch_subject == subject);
        });
    };
    // Hands out pending cases; a worker keeps to the subject it drew last when one is left, so
    // its scene cache and the upload it holds are used, then takes the one it loaded ahead.
    auto dispatch = [&] {
        for (Worker& w : workers) {
            while (w.cmd_fd >= 0 && !pending.empty() && w.in_flight.size() < kInFlight && !g_snapshot_interrupted) {
                if (!w.in_flight.empty() && suspect[w.in_flight.front()]) break;  // a suspect runs alone
                auto find = [&](auto&& want) { return std::find_if(pending.begin(), pending.end(), want); };
                auto pick = find([&](std::size_t i) { return cases[i].subject.string() == w.last_subject; });
                if (pick == pending.end() && !w.prefetch_subject.empty())
                    pick = find([&](std::size_t i) { return cases[i].subject.string() == w.prefetch_subject; });
                if (pick == pending.end())
                    pick = find([&](std::size_t i) { return !claimed_by_other(w, cases[i].subject.string()); });
                if (pick == pending.end()) pick = pending.begin();
                if (suspect[*pick] && !w.in_flight.empty()) break;
                std::size_t index = *pick;
                CaseCommand command{static_cast<std::uint32_t>(index),
                                    std::none_of(pending.begin(), pending.end(), [&](std::size_t other) {
                                        return other != index && cases[other].subject == cases[index].subject;
                                    })};
                // The next subject this worker will draw: the first pending one nobody else holds.
                const std::string subject = cases[index].subject.string();
                auto next = find([&](std::size_t i) {
                    const std::string s = cases[i].subject.string();
                    return s != subject && !claimed_by_other(w, s);
                });
                if (next != pending.end() && !suspect[index]) command.prefetch = static_cast<std::uint32_t>(*next);
                if (!write_all(w.cmd_fd, &command, sizeof command)) {
                    close_fd(w.cmd_fd);
                    break;
                }
                pending.erase(pick);
                w.in_flight.push_back(index);
                w.last_subject = subject;
                w.prefetch_subject = command.prefetch == kNoPrefetch ? "" : cases[command.prefetch].subject.string();
            }
            // Nothing left to hand out: closing the pipe tells the worker to finish and exit.
            if ((pending.empty() || g_snapshot_interrupted) && w.cmd_fd >= 0) close_fd(w.cmd_fd);
        }
    };

    const int count = std::max(1, std::min<int>(jobs, static_cast<int>(cases.size())));
    for (int i = 0; i < count; ++i)
        if (!spawn()) break;
    if (workers.empty()) throw Error(std::string("cannot start a worker process: ") + std::strerror(errno));

    for (;;) {
        // A worker lost while cases remain is replaced.
        bool accepting = false;
        for (const Worker& w : workers) accepting = accepting || w.cmd_fd >= 0;
        if (!pending.empty() && !accepting && !g_snapshot_interrupted) spawn();
        dispatch();
        std::vector<pollfd> fds;
        std::vector<std::size_t> owner;
        for (std::size_t i = 0; i < workers.size(); ++i)
            if (workers[i].result_fd >= 0) {
                fds.push_back({workers[i].result_fd, POLLIN, 0});
                owner.push_back(i);
            }
        if (fds.empty()) break;
        if (::poll(fds.data(), fds.size(), -1) < 0) {
            if (errno == EINTR) continue;
            throw Error(std::string("poll failed: ") + std::strerror(errno));
        }
        for (std::size_t f = 0; f < fds.size(); ++f) {
            if (!(fds[f].revents & (POLLIN | POLLHUP | POLLERR))) continue;
            Worker& w = workers[owner[f]];
            char chunk[65536];
            ssize_t n = ::read(w.result_fd, chunk, sizeof chunk);
            if (n < 0 && errno == EINTR) continue;
            if (n > 0) {
                w.buffer.append(chunk, static_cast<std::size_t>(n));
                for (std::size_t eol; (eol = w.buffer.find('\n')) != std::string::npos;) {
                    Json line = Json::parse(w.buffer.substr(0, eol));
                    w.buffer.erase(0, eol + 1);
                    std::size_t index = line.at("index").get<std::size_t>();
                    std::erase(w.in_flight, index);
                    finish_case(index, CaseResult::from_json(line.at("result")));
                }
                continue;
            }
            // End of the worker's results: it exited, normally or not.
            close_fd(w.result_fd);
            close_fd(w.cmd_fd);
            int status = 0;
            ::waitpid(w.pid, &status, 0);
            if (w.in_flight.empty()) continue;
            std::string how = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
                                                        strsignal(WTERMSIG(status)) + ")"
                                                  : "exited with status " + std::to_string(WEXITSTATUS(status));
            if (g_snapshot_interrupted) {
                w.in_flight.clear();
                continue;
            }
            // With one case in hand the culprit is known; otherwise each case is tried again alone.
            if (w.in_flight.size() == 1 && suspect[w.in_flight.front()]) {
                CaseResult r;
                r.name = cases[w.in_flight.front()].name;
                r.subject = cases[w.in_flight.front()].subject.string();
                r.status = CaseStatus::error;
                r.message = cases[w.in_flight.front()].subject.string() + ": the worker process drawing this case " + how;
                finish_case(w.in_flight.front(), std::move(r));
            } else {
                for (auto it = w.in_flight.rbegin(); it != w.in_flight.rend(); ++it) {
                    suspect[*it] = true;
                    pending.push_front(*it);
                }
            }
            w.in_flight.clear();
        }
    }
    interrupted = received < cases.size();
    for (std::size_t i = 0; i < cases.size(); ++i)
        if (!have[i]) {
            results[i].name = cases[i].name;
            results[i].subject = cases[i].subject.string();
            results[i].status = CaseStatus::error;
            results[i].message = "not run (interrupted)";
        }
    return results;
}

}  // namespace eclat::cli
