// The interactive viewer under Xvfb (SDL2's x11 driver, Mesa llvmpipe through GLX), driven by
// its --script mode, whose keys go through SDL's event queue like a user's. A frame is drawn,
// and each key does what it is named for: the frame after "1" is the offscreen render with
// shadows off, the frame after two PageDowns the render at depth 2 (the mirror shows less).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "support/runtime_test_support.h"

namespace {

namespace fs = std::filesystem;
using sbrt_test::TempDir;

#define EXPECT_HAS(haystack, needle) \
  EXPECT_NE((haystack).find(needle), std::string::npos) << (haystack)

// An Xvfb server on a free display number, stopped by the destructor.
class Xvfb {
 public:
  bool start() {
    for (int attempt = 0; attempt < 20; ++attempt) {
      const int n = 100 + static_cast<int>((::getpid() * 7 + attempt * 13) % 800);
      const std::string socket = "/tmp/.X11-unix/X" + std::to_string(n);
      if (fs::exists(socket) || fs::exists("/tmp/.X" + std::to_string(n) + "-lock")) continue;
      pid_ = ::fork();
      if (pid_ == 0) {
        const int null = ::open("/dev/null", O_WRONLY);
        ::dup2(null, 1);
        ::dup2(null, 2);
        const std::string display = ":" + std::to_string(n);
        ::execlp("Xvfb", "Xvfb", display.c_str(), "-screen", "0", "320x240x24", "-nolisten", "tcp",
                 static_cast<char*>(nullptr));
        ::_exit(127);
      }
      for (int i = 0; i < 100; ++i) {
        if (fs::exists(socket)) {
          display_ = ":" + std::to_string(n);
          return true;
        }
        int status = 0;
        if (::waitpid(pid_, &status, WNOHANG) == pid_) break;  // lost a race for the number
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      stop();
    }
    return false;
  }
  void stop() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      ::waitpid(pid_, nullptr, 0);
    }
    pid_ = -1;
  }
  ~Xvfb() { stop(); }
  const std::string& display() const { return display_; }

 private:
  pid_t pid_ = -1;
  std::string display_;
};

bool have_xvfb() {
  return std::system("command -v Xvfb >/dev/null 2>&1") == 0;
}

class RuntimeViewer : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have_xvfb()) GTEST_SKIP() << "Xvfb is not installed";
    ASSERT_TRUE(xvfb_.start()) << "could not start Xvfb";
  }
  sbrt_test::CommandResult viewer(const std::string& args) {
    return sbrt_test::run(std::string(SB_VIEWER_EXE) + " " + sbrt_test::lite_variants().string() +
                              " --variant lite-glsl330 --size 96x72 --paused " + args,
                          "DISPLAY=" + xvfb_.display() + " SDL_VIDEODRIVER=x11");
  }
  sbrt_test::CommandResult offscreen(const std::string& args, const fs::path& out) {
    return sbrt_test::run(sbrt_test::cli() + " render " + sbrt_test::lite_variants().string() +
                          " --variant lite-glsl330 --size 96x72 " + args + " -o " + out.string());
  }
  Xvfb xvfb_;
  TempDir dir_{"viewer"};
};

TEST_F(RuntimeViewer, DrawsAFrameAndKeysDoWhatTheyAreNamedFor) {
  const std::string a = (dir_ / "a.png").string(), b = (dir_ / "b.png").string(),
                    c = (dir_ / "c.png").string(), d = (dir_ / "d.png").string();
  auto r =
      viewer("--view mirror --script \"shot:" + a + " key:1 shot:" + b + " key:1 shot:" + c +
             " key:PageDown key:PageDown shot:" + d + " key:G key:N key:C key:X key:V key:P\"");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_HAS(r.out, "chose lite-glsl330");
  // Each toggle is echoed, in order.
  const char* echoes[] = {"shadows off", "shadows on",      "depth 3",         "depth 2",
                          "glow off",    "normal maps off", "colour mode BRB", "colour mode RGB",
                          "v-sync",      "time running"};
  std::size_t at = 0;
  for (const char* e : echoes) {
    const std::size_t found = r.out.find(e, at);
    ASSERT_NE(found, std::string::npos) << "missing \"" << e << "\" after offset " << at << ":\n"
                                        << r.out;
    at = found;
  }
  // The first frame is the scene as the offscreen runtime draws it.
  ASSERT_EQ(offscreen("--view mirror", dir_ / "ref.png").status, 0);
  sbrt_test::expect_equivalent(dir_ / "ref.png", a);  // a window against an FBO
  // "1" turned the shadows off, and on again.
  EXPECT_GT(sbrt_test::share_different(a, b), 0.005);
  ASSERT_EQ(offscreen("--view mirror --set shadows=off", dir_ / "ref-noshadow.png").status, 0);
  sbrt_test::expect_equivalent(dir_ / "ref-noshadow.png", b);
  sbrt_test::expect_identical(a, c);
  // Two PageDowns took the depth from 4 to 2: the mirror's reflections of mirrors change.
  EXPECT_GT(sbrt_test::share_different(a, d), 0.005);
  ASSERT_EQ(offscreen("--view mirror --set depth=2", dir_ / "ref-depth2.png").status, 0);
  sbrt_test::expect_equivalent(dir_ / "ref-depth2.png", d);
}

TEST_F(RuntimeViewer, MovesAndLooks) {
  auto shot = [&](const char* name) { return (dir_ / name).string(); };
  auto r =
      viewer("--script \"shot:" + shot("a.png") + " down:W frames:20 up:W shot:" + shot("b.png") +
             " drag:60,0 shot:" + shot("c.png") +
             " down:Left_Shift down:S frames:20 up:S up:Left_Shift shot:" + shot("slow.png") +
             " down:S frames:20 up:S shot:" + shot("fast.png") + "\"");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_GT(sbrt_test::share_different(shot("a.png"), shot("b.png")), 0.05);  // W moved forward
  EXPECT_GT(sbrt_test::share_different(shot("b.png"), shot("c.png")), 0.05);  // the drag turned
  // Shift slows: 20 frames of S with it change the picture less than 20 frames without it.
  const double slow = sbrt_test::share_different(shot("c.png"), shot("slow.png"));
  const double fast = sbrt_test::share_different(shot("slow.png"), shot("fast.png"));
  EXPECT_GT(slow, 0.0);
  EXPECT_LT(slow, fast);
  EXPECT_HAS(r.out, "window title: shaderbake-viewer: lite-glsl330 | ");
  EXPECT_HAS(r.out, " FPS | depth 4");
}

TEST_F(RuntimeViewer, BadArgumentsAreErrors) {
  auto r = viewer("--script \"key:NoSuchKey\"");
  EXPECT_NE(r.status, 0);
  EXPECT_HAS(r.err, "unknown key \"NoSuchKey\"");
  auto v = viewer("--view nowhere --frames 1");
  EXPECT_NE(v.status, 0);
  EXPECT_HAS(v.err, "no view \"nowhere\"");
}

}  // namespace
