// slam-adapter: serves a built-in algorithm over the adapter protocol on stdin/stdout, for
// `slam-run --exec` and for containers. An adapter for another algorithm is this file with that algorithm
// registered (docs/adapter-protocol.md; examples/adapter/ builds one out of tree).
#include "run/adapter.hpp"

int main(int argc, char** argv) {
    return slamfuse::run::adapter_main("slam-adapter", argc, argv);
}
