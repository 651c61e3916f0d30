// Rendering benchmark, one run: per-stage frame rates at 1280x720 with 4x MSAA (scene, overlay, resolve +
// readback, PNG writing, H.264 encoding), the encoder against the ffmpeg CLI on the same raw frames and
// settings, `ccsim run` end to end, and peak memory of `ccsim run` for 30 s against 300 s of video.
// Usage: ccsim_render_bench [--frames N] [--skip-memory]   (prints a Markdown table; docs/benchmarks.md)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "ccsim/plant/plant.hpp"
#include "ccsim/render/image_io.hpp"
#include "ccsim/render/renderer.hpp"
#include "ccsim/scenario/load.hpp"
#include "ccsim/sim/plots.hpp"
#include "ccsim/sim/scene_builder.hpp"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// Runs a shell command in a child; returns wall seconds and the child's peak RSS (MiB).
struct ChildRun {
  int status = -1;
  double wall_s = 0;
  double max_rss_mib = 0;
};
ChildRun runChild(const std::string& cmd) {
  ChildRun r;
  const auto t0 = Clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  r.wall_s = msSince(t0) / 1000.0;
  r.status = status;
  r.max_rss_mib = static_cast<double>(ru.ru_maxrss) / 1024.0;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  int n_frames = 60;
  bool memory = true;
  int msaa = 4;
  bool fxaa = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) n_frames = std::atoi(argv[++i]);
    if (a == "--skip-memory") memory = false;
    if (a == "--msaa" && i + 1 < argc) msaa = std::atoi(argv[++i]);
    if (a == "--fxaa") fxaa = true;
  }
  const fs::path src = CCSIM_SOURCE_DIR;
  const std::string exe = CCSIM_EXE;
  const fs::path tmp = fs::temp_directory_path() / ("ccsim_render_bench_" + std::to_string(getpid()));
  fs::create_directories(tmp);

  // A real scene: the demo scenario's chaser and target, caption and three live plot panels.
  const auto loaded = ccsim::scenario::loadScenario((src / "scenarios/demo/approach_joint_pd.yaml").string(), {});
  const auto& sc = loaded.scenario;
  ccsim::plant::Plant plant(sc);
  ccsim::sim::TelemetryStore store({"t_s", "contact_force_N", "contact_force_desired_N", "attitude_error_deg",
                                    "tau1_Nm", "tau2_Nm", "tau3_Nm"});
  for (int i = 0; i < 1200; ++i) {
    const double t = i * 0.01;
    store.add({t, t > 6 ? 5 + std::sin(t * 9) : 0.0, t > 6 ? 5.0 : 0.0, 3 * std::sin(t / 2), std::sin(t), std::cos(t),
               0.2 * t});
  }
  ccsim::render::RendererConfig rc;
  rc.width = 1280;
  rc.height = 720;
  rc.msaa_samples = fxaa ? 0 : msaa;
  rc.fxaa = fxaa;
  rc.fps = 30;
  rc.shader_dir = (src / "shaders").string();
  rc.mesh_dir = (src / "assets/meshes").string();
  rc.font_path = sc.render.font_path;
  rc.font_size_px = 18;
  rc.profile_stages = true;
  ccsim::render::Renderer renderer(rc);

  std::vector<double> scene_ms, overlay_ms, readback_ms, total_ms, png_ms;
  std::vector<ccsim::render::Image> frames;
  for (int k = -5; k < n_frames; ++k) {
    ccsim::plant::PlantState st = plant.state();
    const double t = 6.0 + std::max(k, 0) / 30.0;
    st.t_s = t;
    st.base.angle_rad += 0.002 * k;  // every frame differs, like a run
    st.base.position_m[0] += 0.001 * k;
    auto scene = ccsim::sim::buildScene(sc, st, {"ccsim bench", "t = " + std::to_string(t), "controller: joint_pd",
                                                 "phase: contact"});
    const std::array<std::array<double, 4>, 3> rects{{{0.66, 0.03, 0.32, 0.3}, {0.66, 0.35, 0.32, 0.28},
                                                      {0.66, 0.65, 0.32, 0.32}}};
    const char* kinds[] = {"force", "attitude_error", "joint_torques"};
    for (int p = 0; p < 3; ++p) {
      ccsim::sim::PanelOptions o;
      o.t_end_s = t;
      auto panel = ccsim::sim::makePanel(kinds[p], store, o);
      panel.x_px = static_cast<float>(rects[p][0] * 1280);
      panel.y_px = static_cast<float>(rects[p][1] * 720);
      panel.width_px = static_cast<float>(rects[p][2] * 1280);
      panel.height_px = static_cast<float>(rects[p][3] * 720);
      panel.x_min = 0;
      panel.x_max = 12;
      panel.cursor_x = t;
      scene.panels.push_back(panel);
    }
    const auto t0 = Clock::now();
    const auto& img = renderer.render(scene);
    const double total = msSince(t0);
    if (k < 0) continue;  // warm-up
    const auto& st_ms = renderer.stageTimes();
    scene_ms.push_back(st_ms.scene_ms);
    overlay_ms.push_back(st_ms.overlay_ms);
    readback_ms.push_back(st_ms.readback_ms);
    total_ms.push_back(total);
    frames.push_back(img);
    const auto t1 = Clock::now();
    ccsim::render::writePng((tmp / "frame.png").string(), img);
    png_ms.push_back(msSince(t1));
  }

  // Encoding: in-process VideoWriter (veryfast, crf 20, 1 thread) vs the ffmpeg CLI on the same raw frames.
  std::vector<double> enc_fps, cli_fps;
  {
    std::ofstream raw(tmp / "frames.rgba", std::ios::binary);
    for (const auto& f : frames) raw.write(reinterpret_cast<const char*>(f.rgba.data()), static_cast<std::streamsize>(f.rgba.size()));
  }
  for (int rep = 0; rep < 3; ++rep) {
    ccsim::render::VideoConfig vc;
    vc.width = 1280;
    vc.height = 720;
    vc.fps = 30;
    vc.crf = 20;
    vc.preset = "veryfast";
    vc.threads = 1;
    const auto t0 = Clock::now();
    {
      ccsim::render::VideoWriter w((tmp / "bench.mp4").string(), vc);
      for (const auto& f : frames) w.addFrame(f);
      w.finish();
    }
    enc_fps.push_back(static_cast<double>(frames.size()) / (msSince(t0) / 1000.0));
    const std::string cmd = "ffmpeg -nostdin -loglevel error -y -f rawvideo -pix_fmt rgba -s 1280x720 -r 30 -i '" +
                            (tmp / "frames.rgba").string() +
                            "' -c:v libx264 -preset veryfast -crf 20 -threads 1 -pix_fmt yuv420p "
                            "-color_primaries bt709 -color_trc bt709 -colorspace bt709 '" +
                            (tmp / "cli.mp4").string() + "'";
    const ChildRun c = runChild(cmd);
    if (c.status != 0) std::fprintf(stderr, "ffmpeg CLI failed (status %d): %s\n", c.status, cmd.c_str());
    cli_fps.push_back(static_cast<double>(frames.size()) / c.wall_s);
  }
  frames.clear();
  frames.shrink_to_fit();

  // ccsim run end to end at 1280x720 with panels (4 s, 120 frames, video + fig8 + plots).
  const std::string panels =
      " --set 'render.panels=[{plot: force, rect: [0.66, 0.03, 0.32, 0.3]}, {plot: attitude_error, rect: [0.66, 0.35, "
      "0.32, 0.28]}, {plot: joint_torques, rect: [0.66, 0.65, 0.32, 0.32]}]'";
  const std::string base_cmd = "'" + exe + "' run '" + (src / "scenarios/demo/approach_joint_pd.yaml").string() +
                               "' --quiet --force" + panels;
  const ChildRun e2e = runChild(base_cmd + " --set simulation.duration_s=4 --set outputs.snapshot_every_frames=0 --out '" +
                                (tmp / "e2e").string() + "'");
  const ChildRun nr = runChild(base_cmd + " --no-render --set simulation.duration_s=4 --out '" + (tmp / "e2e_nr").string() + "'");

  ChildRun m30, m300;
  if (memory) {
    const std::string mem = base_cmd + " --set render.width=320 --set render.height=240 --set outputs.snapshot_every_frames=0"
                                       " --set outputs.fig8=false --set outputs.plots=false";
    m30 = runChild(mem + " --set simulation.duration_s=30 --out '" + (tmp / "m30").string() + "'");
    m300 = runChild(mem + " --set simulation.duration_s=300 --out '" + (tmp / "m300").string() + "'");
  }
  fs::remove_all(tmp);

  auto fps = [](double ms) { return ms > 0 ? 1000.0 / ms : 0.0; };
  const ccsim::render::ContextInfo& info = renderer.info();
  std::printf("renderer: %s, %d MSAA samples, 1280x720, %d frames, LP_NUM_THREADS=%s\n\n", info.renderer.c_str(),
              info.samples, n_frames, std::getenv("LP_NUM_THREADS") ? std::getenv("LP_NUM_THREADS") : "(default)");
  std::printf("| stage | median ms/frame | fps |\n|---|---|---|\n");
  std::printf("| scene (shadow + lit pass, MSAA 4x) | %.2f | %.1f |\n", median(scene_ms), fps(median(scene_ms)));
  std::printf("| overlay (caption + 3 plot panels) | %.2f | %.1f |\n", median(overlay_ms), fps(median(overlay_ms)));
  std::printf("| resolve + readback | %.2f | %.1f |\n", median(readback_ms), fps(median(readback_ms)));
  std::printf("| render total | %.2f | %.1f |\n", median(total_ms), fps(median(total_ms)));
  std::printf("| PNG write (zlib 1, SUB) | %.2f | %.1f |\n", median(png_ms), fps(median(png_ms)));
  std::printf("| H.264 encode in-process (veryfast, crf 20, 1 thread) | %.2f | %.1f |\n", 1000.0 / median(enc_fps),
              median(enc_fps));
  std::printf("| ffmpeg CLI, same raw frames and settings | %.2f | %.1f |\n\n", 1000.0 / median(cli_fps), median(cli_fps));
  std::printf("encode ratio in-process / CLI: %.2f\n", median(enc_fps) / median(cli_fps));
  std::printf("ccsim run end to end (4 s, 120 frames 1280x720 + video + fig8 + plots): %.2f s wall (status %d), "
              "%.1f frames/s; --no-render: %.2f s\n", e2e.wall_s, e2e.status, 120.0 / e2e.wall_s, nr.wall_s);
  if (memory)
    std::printf("peak RSS of ccsim run, 320x240 video + 3 panels: 30 s %.1f MiB (status %d), 300 s %.1f MiB (status %d): "
                "ratio %.3f\n", m30.max_rss_mib, m30.status, m300.max_rss_mib, m300.status,
                m300.max_rss_mib / std::max(m30.max_rss_mib, 1e-9));
  return 0;
}
