#include "plot/gnuplot.hpp"

#include <cmath>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace slamfuse::plot {

void run_gnuplot(const std::string& gnuplot, const std::string& path, const std::string& script) {
    {
        std::ofstream out(path, std::ios::binary);
        out << script;
        if (!out) throw std::runtime_error(path + ": cannot write");
    }
    const std::string log = path + ".log";
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            ::dup2(fd, STDERR_FILENO);
            ::dup2(fd, STDOUT_FILENO);
        }
        const int null = ::open("/dev/null", O_RDONLY);
        if (null >= 0) ::dup2(null, STDIN_FILENO);
        ::execlp(gnuplot.c_str(), gnuplot.c_str(), path.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
        throw std::runtime_error("cannot run '" + gnuplot + "': install gnuplot (Debian gnuplot-nox)");
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::string msg = text.str();
        if (msg.size() > 400) msg = msg.substr(0, 400) + "...";
        throw std::runtime_error("gnuplot failed on " + path + ": " + msg);
    }
    ::unlink(log.c_str());
}

std::string quote(const std::string& s) {
    std::string out = "'";
    for (char ch : s)
        out += ch == '\'' ? std::string("''") : std::string(1, ch);
    return out + "'";
}

std::string number(double v) {
    if (!std::isfinite(v)) return "NaN";
    std::ostringstream o;
    o.precision(10);
    o << v;
    return o.str();
}

std::string both_terminals(const std::string& dir, const std::string& name, int width, int height,
                           const std::string& body) {
    std::ostringstream s;
    s << "set datafile missing 'NaN'\nset termoption noenhanced\n";
    s << "set terminal pngcairo noenhanced size " << width << "," << height << " font 'DejaVu Sans,10'\n";
    s << "set output " << quote(dir + "/" + name + ".png") << "\n" << body << "\nunset output\n";
    s << "reset session\nset datafile missing 'NaN'\nset termoption noenhanced\n";
    s << "set terminal svg noenhanced size " << width << "," << height
      << " font 'DejaVu Sans,10' background '#ffffff'\n";
    s << "set output " << quote(dir + "/" + name + ".svg") << "\n" << body << "\nunset output\n";
    return s.str();
}

} // namespace slamfuse::plot
