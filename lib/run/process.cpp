#include "run/process.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <system_error>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace slamfuse::run {

namespace {

[[noreturn]] void fail(const std::string& what) {
    throw std::system_error(errno, std::generic_category(), what);
}

void make_pipe(int fds[2]) {
    if (pipe2(fds, O_CLOEXEC) != 0) fail("pipe");
}

/// posix_spawnp with the child's stdin/stdout/stderr taken from the given fds (-1: inherit), in a process
/// group of its own, or with `session`, in a session of its own.
pid_t spawn(const std::vector<std::string>& argv, int in, int out, int err, bool session = false) {
    if (argv.empty()) throw std::invalid_argument("empty command");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    if (in >= 0) posix_spawn_file_actions_adddup2(&actions, in, 0);
    if (out >= 0) posix_spawn_file_actions_adddup2(&actions, out, 1);
    if (err >= 0) posix_spawn_file_actions_adddup2(&actions, err, 2);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    posix_spawnattr_setpgroup(&attr, 0);
    sigset_t defaults;
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGPIPE); // we ignore SIGPIPE; the child gets the default back
    posix_spawnattr_setsigdefault(&attr, &defaults);
    posix_spawnattr_setflags(&attr,
                             (session ? POSIX_SPAWN_SETSID : POSIX_SPAWN_SETPGROUP) | POSIX_SPAWN_SETSIGDEF);
    std::vector<char*> args;
    for (const std::string& a : argv)
        args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = -1;
    const int rc = posix_spawnp(&pid, args[0], &actions, &attr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    if (rc != 0) {
        errno = rc;
        fail("cannot run '" + argv[0] + "'");
    }
    return pid;
}

} // namespace

pid_t spawn_detached(const std::vector<std::string>& argv, int in) {
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    const pid_t pid = spawn(argv, in, null, null, true);
    if (null >= 0) ::close(null);
    return pid;
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv, ChildOptions options) {
    int fds[6] = {-1, -1, -1, -1, -1, -1}; // to the child, from it, its stderr
    const auto close_all = [&] {
        for (int fd : fds)
            if (fd >= 0) ::close(fd);
    };
    try {
        make_pipe(fds);
        make_pipe(fds + 2);
        if (options.keep_stderr) make_pipe(fds + 4);
        pid_ = spawn(argv, fds[0], fds[3], fds[5]);
    } catch (...) {
        close_all();
        throw;
    }
    ::close(fds[0]);
    ::close(fds[3]);
    in_ = fds[1];
    out_ = fds[2];
    if (options.keep_stderr) {
        ::close(fds[5]);
        stderr_ = std::make_unique<StderrTail>(fds[4], options.stderr_sink);
    }
    watch_ = std::make_unique<ExitWatch>(pid_, [this, on_exit = std::move(options.on_exit)] {
        exited_ = true;
        kill();
        if (on_exit) on_exit();
    });
}

ChildProcess::~ChildProcess() {
    end();
    if (out_ >= 0) ::close(out_);
}

void ChildProcess::end() {
    kill(); // before its stdin closes: an end of input it saw first would have it say so on stderr
    close_stdin();
    if (!reaped_) wait();
    watch_.reset();
}

std::string ChildProcess::stderr_tail(std::chrono::milliseconds grace) {
    return stderr_ ? stderr_->text(grace) : std::string();
}

void ChildProcess::close_stdin() {
    if (in_ >= 0) ::close(in_);
    in_ = -1;
}

void ChildProcess::kill() {
    if (pid_ > 0 && !reaped_) ::kill(-pid_, SIGKILL);
}

int ChildProcess::wait() {
    if (reaped_) return status_;
    while (waitpid(pid_, &status_, 0) < 0 && errno == EINTR) {
    }
    reaped_ = true;
    return status_;
}

std::string ChildProcess::describe_exit(bool relayed) {
    const auto killed_by = [](int signal) {
        const char* abbrev = sigabbrev_np(signal);
        return "killed by signal " + std::to_string(signal) + " (SIG" + (abbrev ? abbrev : "?") + ")";
    };
    const int status = wait();
    if (WIFEXITED(status)) {
        const int code = WEXITSTATUS(status);
        if (relayed && code > 128 && code < 128 + NSIG)
            return killed_by(code - 128) + " inside the container (docker exec's status " +
                   std::to_string(code) + ")";
        return "exited with status " + std::to_string(code);
    }
    if (WIFSIGNALED(status)) return killed_by(WTERMSIG(status));
    return "ended with wait status " + std::to_string(status);
}

std::vector<std::string> split_command(const std::string& command) {
    std::vector<std::string> words;
    std::string word;
    bool in_word = false;
    for (std::size_t i = 0; i < command.size(); ++i) {
        const char c = command[i];
        if (c == '\'' || c == '"') {
            const auto close = command.find(c, i + 1);
            if (close == std::string::npos)
                throw std::invalid_argument("unbalanced quote in '" + command + "'");
            word += command.substr(i + 1, close - i - 1);
            in_word = true;
            i = close;
        } else if (c == '\\' && i + 1 < command.size()) {
            word += command[++i];
            in_word = true;
        } else if (c == ' ' || c == '\t' || c == '\n') {
            if (in_word) words.push_back(word);
            word.clear();
            in_word = false;
        } else {
            word += c;
            in_word = true;
        }
    }
    if (in_word) words.push_back(word);
    return words;
}

Captured capture(const std::vector<std::string>& argv) {
    Captured result;
    int out[2], err[2];
    make_pipe(out);
    make_pipe(err);
    pid_t pid = -1;
    try {
        pid = spawn(argv, -1, out[1], err[1]);
    } catch (const std::exception& e) {
        for (int fd : {out[0], out[1], err[0], err[1]})
            ::close(fd);
        result.err = e.what();
        return result;
    }
    ::close(out[1]);
    ::close(err[1]);
    auto drain = [](int fd, std::string& into) {
        char buf[4096];
        for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) != 0;) {
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) break;
            into.append(buf, static_cast<std::size_t>(n));
        }
        ::close(fd);
    };
    std::thread err_reader(drain, err[0], std::ref(result.err));
    drain(out[0], result.out);
    err_reader.join();
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

} // namespace slamfuse::run
