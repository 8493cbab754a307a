#include "errors/report.hpp"

#include "errors/errors.hpp"
#include "stream/error.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>

namespace slamfuse {

int report_errors(std::string_view tool, const std::function<int()>& body) {
    std::signal(SIGPIPE, SIG_IGN);
    const auto print = [&](const char* message) {
        std::fprintf(stderr, "%.*s: error: %s\n", static_cast<int>(tool.size()), tool.data(), message);
        std::fflush(stderr);
    };
    try {
        const int code = body();
        // What a tool printed must have reached its file (a full disk is a failure, not exit 0). errno is
        // that of the failed write, also when the tool flushed itself (nothing since has failed).
        if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
            if (errno == EPIPE) return kOk;
            const std::string reason = errno ? std::strerror(errno) : "write error";
            print(("cannot write the standard output: " + reason).c_str());
            return kFailure;
        }
        return code;
    } catch (const stream::BrokenPipe&) {
        return kOk;
    } catch (const UsageError& e) {
        print(e.what());
        return kUsage;
    } catch (const stream::StreamError& e) {
        print(e.what());
        return kCorrupt;
    } catch (const Failure& e) {
        print(e.what());
        return e.code();
    } catch (const std::exception& e) {
        print(e.what());
        return kFailure;
    }
}

} // namespace slamfuse
