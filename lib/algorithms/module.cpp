// The entry of an algorithm module (slamfuse-algorithms-NAME.so): every algorithm its objects registered.
#include "algorithm/registry.hpp"
#include "modules/modules.hpp"

namespace {
const slamfuse::algorithm::AlgorithmModule kModule{slamfuse::algorithm::algorithms};
}

SLAMFUSE_MODULE(kModule)
