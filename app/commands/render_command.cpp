// `swarmrl render`: a picture of one logged episode (PNG), optionally an
// animated GIF of it step by step.
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "app/commands.h"
#include "app/render/episode_render.h"

namespace swarmrl::cli {

Command add_render_command(CLI::App& parent) {
  struct Options {
    std::string log;
    int episode = 0;
    std::string out;
    std::string gif;
  };
  auto options = std::make_shared<Options>();
  Command command = make_command(parent, "render", "Draw a logged episode with gnuplot (PNG, optional GIF)");
  CLI::App& app = *command.app;
  app.add_option("--log", options->log, "Episode log (from rollout or eval --log)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--episode", options->episode, "Episode number in the log")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--out", options->out, "PNG to write")->required();
  app.add_option("--gif", options->gif, "Also write an animated GIF of the mission");
  command.run = [options] {
    std::ifstream in(options->log, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read episode log '" + options->log + "'");
    const EpisodeTrace trace = read_episode(in, options->episode, options->log);
    run_gnuplot(png_script(trace, options->out));
    std::cout << "wrote " << options->out << "\n";
    if (!options->gif.empty()) {
      run_gnuplot(gif_script(trace, options->gif));
      std::cout << "wrote " << options->gif << "\n";
    }
    return 0;
  };
  return command;
}

}  // namespace swarmrl::cli
