// `shaderbake serve DIR`: serves a built variant directory and the WebGL viewer on loopback,
// read-only, until SIGINT or SIGTERM.
#include <unistd.h>

#include <csignal>
#include <iostream>
#include <memory>
#include <thread>

#include "cli/command_context.h"
#include "cli/commands.h"
#include "devtools/serve.h"

namespace sb {
namespace {

struct ServeArgs {
  std::string dir;
  std::string web_root = SHADERBAKE_SOURCE_DIR "/runtime/web";
  std::string host = "127.0.0.1";
  int port = 8080;
  bool quiet = false;
  std::string collect;
};

int run_serve(const ServeArgs& a) {
  // Block the stop signals in every thread (httplib's workers inherit the mask), then wait for
  // them on one thread that stops the server: stop() is not async-signal-safe.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  CommandContext ctx;
  ServeOptions options;
  options.variants_dir = a.dir;
  options.web_dir = a.web_root;
  options.host = a.host;
  options.port = a.port;
  options.log_requests = !a.quiet;
  options.collect_dir = a.collect;
  auto server = StaticServer::create(options, ctx.diags);
  ctx.report();
  if (!server) return 1;
  std::cout << "serving " << server->url() << " (viewer from " << a.web_root << ", " << a.dir
            << " at " << server->url() << "variants/), port " << server->port() << "; Ctrl-C stops"
            << std::endl;

  std::thread waiter([&server, stop_signals] {
    int sig = 0;
    sigwait(&stop_signals, &sig);
    server->stop();
  });
  bool ok = server->run();
  if (!ok) {
    // The listener ended on its own: wake the waiter so it can be joined.
    kill(getpid(), SIGTERM);
  }
  waiter.join();
  return ok ? 0 : 1;
}

}  // namespace

void register_serve_command(CLI::App& app, CommandRunners& runners) {
  auto args = std::make_shared<ServeArgs>();
  auto* cmd = app.add_subcommand(
      "serve", "Serve a variant directory and the WebGL viewer on 127.0.0.1 (read-only)");
  cmd->add_option("dir", args->dir, "Variant directory (shaderbake build -o DIR)")->required();
  cmd->add_option("--port", args->port, "TCP port; 0 picks a free one")->capture_default_str();
  cmd->add_option("--host", args->host, "Loopback address to bind (127.0.0.1, ::1, localhost)")
      ->capture_default_str();
  cmd->add_option("--web-root", args->web_root, "Directory of the viewer page")
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "Do not log requests");
  cmd->add_option("--collect", args->collect,
                  "Store the field records the page's self-test POSTs to /collect here (a "
                  "directory outside the served ones; never served)");
  runners["serve"] = [args] { return run_serve(*args); };
}

}  // namespace sb
