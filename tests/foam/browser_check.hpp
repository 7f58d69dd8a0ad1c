// Opens a report in headless Chromium, as a reader would: from a copy in another folder (the report must be
// self-contained), at a phone's width, and reports how many images loaded, how many did not, the console errors
// and load errors, and the page's width; a screenshot is kept in build/test-results/screenshots/ as an artifact.
#pragma once

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "foam_test_util.hpp"

namespace mpsv::foamtest {

struct BrowserView {
  int images = -1, broken = -1, errors = -1, width = -1;
  int view = -1;       // the layout viewport's width (Chromium's headless window is at least about 500 px wide)
  std::string detail;  // the console and load errors
};

inline bool chromiumAbsent() { return !onPath("chromium"); }

// A probe placed first in <head>: it records console.error calls and failed loads (capture phase), and after the
// load event writes the counts into the title, which --dump-dom prints.
inline const char* kBrowserProbe =
    "<script>(function(){var e=[];var ce=console.error;console.error=function(){e.push([].join.call(arguments,' '));"
    "ce.apply(console,arguments);};window.addEventListener('error',function(x){e.push('load error '+"
    "((x.target&&x.target.src)?x.target.src.slice(0,60):x.message));},true);window.addEventListener('load',"
    "function(){var i=document.images,b=0;for(var k=0;k<i.length;k++)if(!i[k].complete||i[k].naturalWidth==0)b++;"
    "document.title='CHECK images='+i.length+' broken='+b+' errors='+e.length+' width='+"
    "document.documentElement.scrollWidth+' view='+window.innerWidth+' detail='+e.join(' | ');});})();</script>";

inline BrowserView viewInBrowser(const fs::path& report, const std::string& artifact, int width = 390) {
  const fs::path dir = fs::path(MPSV_TEST_OUTPUT) / "browser" / artifact;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ifstream in(report);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string html = ss.str();
  const auto head = html.find("<head>");
  if (head == std::string::npos) return {};
  fs::copy_file(report, dir / "report.html");
  std::ofstream(dir / "probe.html") << html.insert(head + 6, kBrowserProbe);
  const std::string chromium = fmt::format(
      "timeout 120 chromium --headless --no-sandbox --disable-gpu "
      "--window-size={},900 --virtual-time-budget=10000",
      width);
  const auto dom = shell(fmt::format("{} --dump-dom 'file://{}' 2>/dev/null", chromium, (dir / "probe.html").string()),
                         dir / "dom.html");
  const fs::path shots = fs::path(MPSV_TEST_OUTPUT).parent_path() / "test-results" / "screenshots";
  fs::create_directories(shots);
  shell(fmt::format("{} --screenshot='{}' 'file://{}'", chromium, (shots / (artifact + ".png")).string(),
                    (dir / "report.html").string()),
        dir / "screenshot.out");
  BrowserView v;
  std::smatch m;
  static const std::regex title(
      "<title>CHECK images=(\\d+) broken=(\\d+) errors=(\\d+) width=(\\d+) view=(\\d+) detail=([^<]*)</title>");
  if (std::regex_search(dom.output, m, title)) {
    v.images = std::stoi(m[1]), v.broken = std::stoi(m[2]), v.errors = std::stoi(m[3]), v.width = std::stoi(m[4]);
    v.view = std::stoi(m[5]);
    v.detail = m[6];
  }
  return v;
}

// The checks every report must pass in the browser.
inline void expectReadsInABrowser(const fs::path& report, const std::string& artifact, int min_images) {
  if (chromiumAbsent()) {
    ADD_FAILURE() << "chromium is not installed (scripts/setup.sh installs it); the report was not opened";
    return;
  }
  const BrowserView v = viewInBrowser(report, artifact);
  std::printf("%s in Chromium (viewport %d px): %d images, %d broken, %d errors, page width %d px\n", artifact.c_str(),
              v.view, v.images, v.broken, v.errors, v.width);
  EXPECT_GE(v.images, min_images) << "the probe did not report (Chromium failed to load the page?)";
  EXPECT_EQ(v.broken, 0);
  EXPECT_EQ(v.errors, 0) << v.detail;
  EXPECT_GT(v.view, 0);
  EXPECT_LE(v.width, v.view) << "wider than the narrowest window: the page scrolls sideways";
  EXPECT_LE(v.view, 600) << "the window was not narrow";
  EXPECT_TRUE(
      fs::exists(fs::path(MPSV_TEST_OUTPUT).parent_path() / "test-results" / "screenshots" / (artifact + ".png")));
}

}  // namespace mpsv::foamtest
