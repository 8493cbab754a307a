// LSD-SLAM's display interface (src/IOWrapper/ImageDisplay.h) for a container without a display: upstream
// implements it with OpenCV's highgui and a display thread (IOWrapper/OpenCV, not built here); the adapter
// shows nothing, and no key is ever pressed.
#include "IOWrapper/ImageDisplay.h"

namespace lsd_slam::Util {

void displayImage(const char* /*windowName*/, const cv::Mat& /*image*/, bool /*autoSize*/) {}
int waitKey(int /*milliseconds*/) {
    return -1;
}
int waitKeyNoConsume(int /*milliseconds*/) {
    return -1;
}
void closeAllWindows() {}

} // namespace lsd_slam::Util
