#include "fuzz/images.hpp"
#include "modules/modules.hpp"

namespace slamfuse::fuzz {

namespace {
int image_threads = 0;
}

void set_image_threads(int threads) {
    image_threads = threads;
}

const ImagePerturbationModule& image_perturbations() {
    static const ImagePerturbationModule& module = []() -> const ImagePerturbationModule& {
        const auto& loaded = modules::get<ImagePerturbationModule>("image-perturbations");
        if (image_threads > 0) loaded.set_threads(image_threads);
        return loaded;
    }();
    return module;
}

std::shared_ptr<ImageBuffers> make_image_buffers() {
    const ImagePerturbationModule& module = image_perturbations();
    return {module.make_buffers(), module.free_buffers};
}

} // namespace slamfuse::fuzz
