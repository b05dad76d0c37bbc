// The viewer's browser page (GET /) in headless Chromium during a real-time flight
// (`trustfly up`: plant, disturbance, controller, logger, viewer): read twice through
// the DevTools protocol (page_check.mjs), once it shows a controller, the page shows
// live data: connected, the
// controller and its mode from ControllerStatus, and a step, a track and a message count
// that grow between the two looks.
#include <gtest/gtest.h>

#include <regex>

#include "viewer_flight.hpp"

using namespace std::chrono_literals;
using namespace tf::testing;

namespace {

/// The text of one id in a "DOMn {json}" line (the JSON of id -> textContent).
std::string dom_value(const std::string& out, const std::string& which, const std::string& id) {
  const auto line_start = out.find(which + " {");
  if (line_start == std::string::npos) return "<no " + which + ">";
  const std::string line = out.substr(line_start, out.find('\n', line_start) - line_start);
  std::smatch m;
  if (!std::regex_search(line, m, std::regex("\"" + id + "\":\"([^\"]*)\""))) return "<no " + id + ">";
  return m[1].str();
}

double as_number(const std::string& s) {
  try {
    return std::stod(s);
  } catch (...) {
    ADD_FAILURE() << "not a number: '" << s << "'";
    return -1;
  }
}

}  // namespace

TEST(ViewerPage, ShowsTheLiveFlightInHeadlessChromium) {
  require_node_packages();
  ASSERT_EQ(std::system("command -v chromium > /dev/null"), 0) << "chromium is not installed (scripts/install-deps)";
  Scratch s("viewer-page");
  const auto port_file = s.dir / "port";
  std::ofstream(s.dir / "m.yaml") << flight_manifest(test_domain_id(43), port_file, "");
  auto up = start({binary_path("services/trustfly/trustfly"), "up", (s.dir / "m.yaml").string(), "--duration", "16",
                   "--run-dir", (s.dir / "run").string()},
                  s.dir, "up");
  const int port = wait_for_port(port_file, *up);
  ASSERT_GT(port, 0) << read_file(s.dir / "up.err");
  auto page = start({"node", "page_check.mjs", "http://127.0.0.1:" + std::to_string(port) + "/", "--ids",
                     "conn,server_status,step,sim_time,track_points,messages,controller,mode,position_error,snapshots,fallback,altitude",
                     "--ready-id", "controller", "--wait-s", "1", "--gap-s", "2", "--screenshot", (s.dir / "page.png").string()},
                    s.dir, "page", source_path("tests/node"));
  ASSERT_EQ(page->wait(120s), 0) << read_file(s.dir / "page.err");
  const std::string out = read_file(s.dir / "page.out");
  ASSERT_EQ(up->wait(120s), 0) << read_file(s.dir / "up.err");

  for (const char* look : {"DOM1", "DOM2"}) {
    SCOPED_TRACE(std::string(look) + "\n" + out);
    EXPECT_EQ(dom_value(out, look, "conn"), "connected");
    // A loaded machine may make the browser fall behind: the viewer then drops the oldest
    // samples and says so; any other server warning is a failure.
    const std::string server_status = dom_value(out, look, "server_status");
    EXPECT_TRUE(server_status.empty() || server_status.starts_with("client not keeping up"))
        << server_status;
    EXPECT_EQ(dom_value(out, look, "controller"), "nominal");  // hover.yaml's default
    EXPECT_EQ(dom_value(out, look, "mode"), "POSITION");
    EXPECT_EQ(dom_value(out, look, "fallback"), "no");
    EXPECT_EQ(dom_value(out, look, "snapshots"), "0 / 0");  // no learner in this set
    EXPECT_GE(as_number(dom_value(out, look, "position_error")), 0.0);
    EXPECT_GT(as_number(dom_value(out, look, "step")), 0.0);
  }
  // Live: everything that counts grew between the two looks.
  for (const char* id : {"step", "sim_time", "track_points", "messages"}) {
    EXPECT_GT(as_number(dom_value(out, "DOM2", id)), as_number(dom_value(out, "DOM1", id))) << id << "\n" << out;
  }
  // Taking off: the vehicle is above the ground at the second look.
  EXPECT_GT(as_number(dom_value(out, "DOM2", "altitude")), 0.05) << out;
  EXPECT_TRUE(std::filesystem::file_size(s.dir / "page.png") > 0);
}
