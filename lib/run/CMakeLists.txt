find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The adapter side of the protocol (docs/adapter-protocol.md): the serve loop, the handshake, shared
# memory, the FIFO channel and the in-process runner that times the algorithm. A third-party adapter links
# this alone (find_package(slamfuse) -> slamfuse::adapter, docs/architecture.md); it needs neither the
# command-line layer nor OpenCV or PCL.
add_library(slam_adapter STATIC adapter.cpp adapter_main.cpp clock.cpp fifo.cpp input_watch.cpp local_runner.cpp protocol.cpp shm.cpp)
target_link_libraries(slam_adapter PUBLIC slam_algorithm slam_errors slam_stream Threads::Threads)

# The driver side: slam-run's drive loop, adapter processes, containers, parameter sources.
if(NOT SLAMFUSE_ADAPTER_ONLY)
  add_library(slam_run STATIC docker.cpp drive.cpp exit_watch.cpp param_sources.cpp process.cpp remote_runner.cpp
    shm_place.cpp stderr_tail.cpp)
  target_link_libraries(slam_run PUBLIC slam_adapter PRIVATE nlohmann_json::nlohmann_json)
endif()
