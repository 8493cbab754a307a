// report.html in headless Chromium: no console messages, every image shown, a screenshot that is not blank.
#include "support_diag.hpp"

#include <doctest/doctest.h>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>

using namespace slamfuse::test;
namespace fs = std::filesystem;

namespace {

struct Browsed {
    Run dom, shot;
    cv::Mat screenshot;
};

Browsed browse(const std::string& html, const std::string& work) {
    const std::string flags =
        "--headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking "
        "--disable-component-update --disable-sync --disable-extensions --enable-logging=stderr --v=0 "
        "--virtual-time-budget=5000 --window-size=1280,2400";
    Browsed b;
    b.dom = sh("chromium " + flags + " --user-data-dir=" + work + "/profile-dom --dump-dom file://" + html);
    b.shot = sh("cd " + work + " && chromium " + flags + " --user-data-dir=" + work +
                "/profile-shot --screenshot=" + work + "/shot.png file://" + html);
    b.screenshot = cv::imread(work + "/shot.png");
    return b;
}

int attribute(const std::string& dom, const std::string& name) {
    std::smatch m;
    if (!std::regex_search(dom, m, std::regex(name + "=\"(\\d+)\""))) return -1;
    return std::stoi(m[1]);
}

bool console_messages(const Run& r) {
    return r.err.find(":CONSOLE") != std::string::npos;
}

} // namespace

TEST_CASE("diagnose report: opens in headless Chromium with every image loaded and no console messages") {
    REQUIRE_MESSAGE(sh("command -v chromium").exit_code == 0,
                    "install Debian's chromium (scripts/packages/diagnose.txt)");
    const Diagnosed d;
    REQUIRE(d.run.exit_code == 0);
    const std::string html = d.out + "/report.html";
    const std::string page = text_of(html);
    CHECK(page.find("http://") == std::string::npos); // nothing from the network
    CHECK(page.find("https://") == std::string::npos);
    std::size_t images = 0;
    for (std::size_t at = page.find("<img"); at != std::string::npos; at = page.find("<img", at + 1))
        ++images;
    CHECK(images == 3 + 5); // three plots, five thumbnails

    // Moved away from its folder, the page still shows everything: the images are embedded.
    const std::string alone = d.dir + "/alone";
    fs::create_directories(alone);
    fs::copy_file(html, alone + "/report.html");
    const Browsed b = browse(alone + "/report.html", d.dir);
    INFO(b.dom.err);
    REQUIRE(b.dom.exit_code == 0);
    CHECK(attribute(b.dom.out, "data-images") == static_cast<int>(images));
    CHECK(attribute(b.dom.out, "data-images-broken") == 0);
    CHECK(b.dom.out.find("<table id=\"numbers\">") != std::string::npos); // the headline numbers, rendered
    CHECK_FALSE(console_messages(b.dom));
    REQUIRE(!b.screenshot.empty());
    cv::Mat gray;
    cv::cvtColor(b.screenshot, gray, cv::COLOR_BGR2GRAY);
    cv::Scalar mean, sd;
    cv::meanStdDev(gray, mean, sd);
    CHECK(sd[0] > 15);                                       // text, plots, pictures
    CHECK(cv::countNonZero(gray < 200) > gray.total() / 50); // more than 2 % of the page is drawn
}

TEST_CASE("diagnose report: the browser check sees a broken image and a script error (control)") {
    REQUIRE(sh("command -v chromium").exit_code == 0);
    const Diagnosed d;
    REQUIRE(d.run.exit_code == 0);
    std::string page = text_of(d.out + "/report.html");
    page.replace(page.find("<img ") + 5, 0, "src=\"missing.png\" data-x=\"");
    page.replace(page.find("</body>"), 0, "<script>no_such_function();</script>");
    const std::string broken = d.dir + "/broken.html";
    { std::ofstream(broken) << page; }
    const Browsed b = browse(broken, d.dir);
    CHECK(attribute(b.dom.out, "data-images-broken") == 1);
    CHECK(console_messages(b.dom));
}
