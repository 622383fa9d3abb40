#include "tests/support/process_runner.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <poll.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

namespace genu::test {

namespace {

struct Pipe {
    int read = -1;
    int write = -1;
};

Pipe makePipe()
{
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) {
        throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    }
    return {fds[0], fds[1]};
}

void closeFd(int& fd)
{
    if (fd >= 0) {
        ::close(fd);
        fd = -1;
    }
}

// In the child: wire the pipes to fds 0..2 and exec; only async-signal-safe calls after fork().
[[noreturn]] void execChild(const std::string& program, std::vector<char*>& argv,
    const ProcessOptions& options, const Pipe& in, const Pipe& out, const Pipe& err)
{
    ::dup2(in.read, STDIN_FILENO);
    ::dup2(out.write, STDOUT_FILENO);
    ::dup2(err.write, STDERR_FILENO);
    if (!options.workingDirectory.empty() && ::chdir(options.workingDirectory.c_str()) != 0) {
        ::_exit(127);
    }
    for (const auto& [name, value] : options.environment) {
        ::setenv(name.c_str(), value.c_str(), 1);
    }
    ::execv(program.c_str(), argv.data());
    const char message[] = "process_runner: exec failed\n";
    const ssize_t ignored = ::write(STDERR_FILENO, message, sizeof message - 1);
    static_cast<void>(ignored);
    ::_exit(127);
}

} // namespace

ProcessResult runProcess(
    const std::string& program, const std::vector<std::string>& args, const ProcessOptions& options)
{
    std::vector<std::string> storage;
    storage.reserve(args.size() + 1);
    storage.push_back(program);
    storage.insert(storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& s : storage) {
        argv.push_back(s.data());
    }
    argv.push_back(nullptr);

    Pipe in = makePipe(), out = makePipe(), err = makePipe();
    const pid_t pid = ::fork();
    if (pid < 0) {
        throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    }
    if (pid == 0) {
        execChild(program, argv, options, in, out, err);
    }
    closeFd(in.read);
    closeFd(out.write);
    closeFd(err.write);
    // A child that exits before reading its stdin must not kill us with SIGPIPE.
    ::fcntl(in.write, F_SETFL, O_NONBLOCK);
    std::signal(SIGPIPE, SIG_IGN);

    ProcessResult result;
    std::size_t written = 0;
    if (options.standardInput.empty()) {
        closeFd(in.write);
    }
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(options.timeoutSeconds);
    char buffer[65536];
    while (out.read >= 0 || err.read >= 0) {
        pollfd fds[3];
        nfds_t count = 0;
        const auto add = [&](int fd, short events) {
            if (fd >= 0) {
                fds[count++] = {fd, events, 0};
            }
        };
        add(out.read, POLLIN);
        add(err.read, POLLIN);
        add(in.write, POLLOUT);
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) {
            ::kill(pid, SIGKILL);
            result.timedOut = true;
            break;
        }
        const int ready = ::poll(fds, count, static_cast<int>(left.count()));
        if (ready < 0 && errno != EINTR) {
            break;
        }
        for (nfds_t k = 0; k < count; ++k) {
            if (fds[k].revents == 0) {
                continue;
            }
            if (fds[k].fd == in.write) {
                const ssize_t n = ::write(in.write, options.standardInput.data() + written,
                    options.standardInput.size() - written);
                if (n > 0) {
                    written += static_cast<std::size_t>(n);
                }
                if (n < 0 && errno != EAGAIN) {
                    closeFd(in.write);
                } else if (written == options.standardInput.size()) {
                    closeFd(in.write);
                }
                continue;
            }
            int& fd = fds[k].fd == out.read ? out.read : err.read;
            std::string& sink = fds[k].fd == out.read ? result.out : result.err;
            const ssize_t n = ::read(fd, buffer, sizeof buffer);
            if (n > 0) {
                sink.append(buffer, static_cast<std::size_t>(n));
            } else if (n == 0 || errno != EINTR) {
                closeFd(fd);
            }
        }
    }
    closeFd(in.write);
    closeFd(out.read);
    closeFd(err.read);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) { }
    if (WIFEXITED(status)) {
        result.exitCode = WEXITSTATUS(status);
    } else if (WIFSIGNALED(status)) {
        result.exitCode = 128 + WTERMSIG(status);
    }
    return result;
}

} // namespace genu::test
