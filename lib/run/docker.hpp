#pragma once
// Running an adapter inside a container: `docker exec -i` into a running one, or one created from an
// image for the run (`docker run -d --network none`, the given folders bind-mounted) and removed after it.
// Every docker problem becomes one clear Failure(kCannotStart).
#include <atomic>
#include <string>
#include <vector>

namespace slamfuse::run {

/// The docker client: $SLAMFUSE_DOCKER, else "docker" on PATH (it honours DOCKER_HOST).
std::string docker_program();

/// Throws unless the daemon answers and `name` is a running container.
void check_container(const std::string& name);

/// `docker exec -i NAME ARGV...` (never -t: a terminal would mangle the binary stream).
std::vector<std::string> exec_command(const std::string& container, const std::vector<std::string>& argv);

/// A name no other run shares, also across hosts and PID namespaces on one daemon:
/// "slamfuse-run-HOST-PID-RANDOM" (RANDOM: 64 bits of /dev/urandom, in hex).
std::string unique_container_name();

/// `docker rm -f` of every container that a RunContainer of this process has made or is making (for an
/// interrupting signal's clean-up, from any thread; their guards then find nothing left to remove).
void remove_run_containers() noexcept;

/// A container created from `image` for one run (`--rm`, labelled slamfuse.run=NAME and
/// slamfuse.host=HOST), removed by remove() or the destructor (also after a failure). A guard process in
/// a session of its own waits on a pipe from us and removes the container when the pipe ends without a
/// word, so that it goes also when slam-run is killed (SIGKILL) or its process group is. The image's
/// default command must keep it alive (`slam-adapter --idle` does).
class RunContainer {
  public:
    /// `mounts`: "HOST_DIR:CONTAINER_DIR[:ro]" bind mounts (the algorithm's volume, a shared folder);
    /// `guarded_folder`: a folder of ours (the shared one) that the guard also removes after a kill.
    RunContainer(const std::string& image, const std::vector<std::string>& mounts,
                 const std::string& guarded_folder = "");
    ~RunContainer(); // remove()
    RunContainer(const RunContainer&) = delete;
    RunContainer& operator=(const RunContainer&) = delete;
    const std::string& name() const { return name_; }
    /// `docker rm -f`, then the guard is told it is done. Once; safe from another thread.
    void remove() noexcept;

  private:
    std::string name_;
    int guard_pipe_ = -1;
    int guard_pid_ = -1;
    std::atomic<bool> removed_{false};
};

} // namespace slamfuse::run
