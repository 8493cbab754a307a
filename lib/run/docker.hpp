#pragma once
// Running an adapter inside a container: `docker exec -i` into a running one, or one created from an
// image for the run (`docker run -d --network none`, the given folders bind-mounted) and removed after it.
// Every docker problem becomes one clear Failure(kCannotStart).
#include <string>
#include <vector>

namespace slamfuse::run {

/// The docker client: $SLAMFUSE_DOCKER, else "docker" on PATH (it honours DOCKER_HOST).
std::string docker_program();

/// Throws unless the daemon answers and `name` is a running container.
void check_container(const std::string& name);

/// `docker exec -i NAME ARGV...` (never -t: a terminal would mangle the binary stream).
std::vector<std::string> exec_command(const std::string& container, const std::vector<std::string>& argv);

/// A container created from `image` for one run; the destructor removes it (also after a failure).
/// The image's default command must keep it alive (`slam-adapter --idle` does).
class RunContainer {
  public:
    /// `mounts`: "HOST_DIR:CONTAINER_DIR[:ro]" bind mounts (the algorithm's volume, a shared folder).
    RunContainer(const std::string& image, const std::vector<std::string>& mounts);
    ~RunContainer();
    RunContainer(const RunContainer&) = delete;
    RunContainer& operator=(const RunContainer&) = delete;
    const std::string& name() const { return name_; }

  private:
    std::string name_;
};

} // namespace slamfuse::run
