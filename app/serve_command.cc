// graspsim serve DIR [--host 127.0.0.1] [--port 8080] [--web DIR]: the browser viewer over a
// campaign or trial directory, until Ctrl+C.
#include <iostream>

#include "app/commands.h"
#include "app/serve_support.h"

namespace graspsim::cli {

Runner addServeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("serve", "Serve a campaign or trial directory to the browser viewer (3D playback, "
                                          "tactile heatmaps, plans, reports; API in docs/http-api.md) until Ctrl+C.");
  auto dir = std::make_shared<std::string>();
  auto flags = std::make_shared<ServeFlags>();
  cmd->add_option("DIR", *dir, "Campaign directory (graspsim run --out) or trial directory (graspsim trial --out)")->required();
  addServeOptions(cmd, *flags, false);
  return [dir, flags]() {
    InterruptWatcher interrupt;
    auto server = startViewer(*dir, *flags, nullptr);
    std::cout << "serving " << *dir << " at " << server->url() << " (Ctrl+C to stop)" << std::endl;
    interrupt.wait();
    server->stop();
    return 0;
  };
}

}  // namespace graspsim::cli
