#include "app/serve_support.h"

#include "app/commands.h"

#include <pthread.h>
#include <signal.h>

#include <condition_variable>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>

namespace graspsim::cli {

void addServeOptions(CLI::App* cmd, ServeFlags& f, bool with_switch) {
  if (with_switch)
    cmd->add_flag("--serve", f.serve, "Serve the output directory to the browser viewer while running, with the running "
                                      "trial streamed live (docs/http-api.md); keeps serving after the run until Ctrl+C");
  cmd->add_option("--host", f.host, "Address to listen on (other than 127.0.0.1 exposes your results to the network)")
      ->capture_default_str();
  cmd->add_option("--port", f.port, "Port (0: any free port)")->check(CLI::Range(0, 65535))->capture_default_str();
  cmd->add_option("--web", f.web, "The built viewer's directory (default: web/dist of this build)");
}

struct InterruptWatcher::Impl {
  sigset_t signals;
  std::thread thread;
  std::mutex mutex;
  std::condition_variable cv;
  bool waiting = false, interrupted = false, closing = false;
};

InterruptWatcher::InterruptWatcher() : impl_(std::make_unique<Impl>()) {
  sigemptyset(&impl_->signals);
  sigaddset(&impl_->signals, SIGINT);
  sigaddset(&impl_->signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &impl_->signals, nullptr);
  impl_->thread = std::thread([impl = impl_.get()] {
    for (;;) {
      int sig = 0;
      sigwait(&impl->signals, &sig);
      std::unique_lock<std::mutex> lock(impl->mutex);
      if (impl->closing) return;
      if (!impl->waiting || impl->interrupted) {
        // Before wait(), or a second signal while a stop hangs (a client that never finishes its
        // request holds a worker): leave at once. Results are on disk already.
        std::cerr << "\ninterrupted; everything finished so far is on disk (resume with --resume)\n";
        std::_Exit(130);
      }
      impl->interrupted = true;
      impl->cv.notify_all();
    }
  });
}

InterruptWatcher::~InterruptWatcher() {
  // Wake the watcher so it can be joined: with `closing` set, the signal only ends its loop.
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->closing = true;
  }
  if (impl_->thread.joinable()) {
    pthread_kill(impl_->thread.native_handle(), SIGTERM);
    impl_->thread.join();
  }
}

void InterruptWatcher::wait() {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  impl_->waiting = true;
  impl_->cv.wait(lock, [&] { return impl_->interrupted; });
}

std::unique_ptr<viewer::ViewerServer> startViewer(const std::string& dir, const ServeFlags& flags, viewer::LiveChannel* live,
                                                  viewer::ResultDirectory::Layout layout, const std::string& trial_id,
                                                  std::shared_ptr<viewer::LiveControl> control) {
  viewer::ServerOptions o;
  o.control = std::move(control);
  o.host = flags.host;
  o.port = flags.port;
  const char* env = std::getenv("GRASPSIM_WEB");
  o.web_root = !flags.web.empty() ? flags.web : env ? env : GRASPSIM_WEB_DIR;
  o.scene_dirs = {assetDir()};  // the trials' scene.xml include the robot cell from the assets they ran with
  auto server = std::make_unique<viewer::ViewerServer>(viewer::ResultDirectory(dir, layout, trial_id), o, live);
  server->start();
  if (o.host != "127.0.0.1" && o.host != "localhost" && o.host != "::1")
    std::cerr << "warning: listening on " << o.host << ": anyone who can reach this machine can read these results\n";
  std::cerr << "viewer: " << server->url() << (live ? " (live)" : "") << "\n";
  return server;
}

std::unique_ptr<LiveSession> LiveSession::startIf(const ServeFlags& flags, const std::string& dir,
                                                  viewer::ResultDirectory::Layout layout, const std::string& trial_id) {
  if (!flags.serve) return nullptr;
  std::unique_ptr<LiveSession> s(new LiveSession);
  std::filesystem::create_directories(dir);
  s->server_ = startViewer(dir, flags, &s->live_, layout, trial_id);
  return s;
}

void LiveSession::serveUntilInterrupted(const std::string& job) {
  std::cerr << job << " done; still serving at " << server_->url() << " (Ctrl+C to stop)" << std::endl;
  interrupt_.wait();
  server_->stop();
}

}  // namespace graspsim::cli
