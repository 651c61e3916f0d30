// Rendering benchmark, one run: per-stage frame times at 1280x720 (scene, overlay with the anti-aliasing pass,
// readback, PNG writing, H.264 encoding), the encoder against the ffmpeg CLI on the same raw frames and
// settings, `ccsim run scenarios/paper/fig5b_ccc_nonideal.yaml` end to end with its video, and peak memory of
// `ccsim run` at 1280x720 for 30 s against 300 s of video.
// Usage: ccsim_render_bench [--frames N] [--aa fxaa|msaa|none] [--look plain|realistic] [--scenario PATH]
//                           [--skip-memory] [--skip-e2e]
// (--scenario: a scenario file relative to the source tree, default scenarios/demo/approach_joint_pd.yaml;
// --look: render.look, default the scenario's; --data: shaders/ and assets/meshes/ from DIR, not the source tree)
// (prints Markdown; docs/benchmarks.md)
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
#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/render/image_io.hpp"
#include "ccsim/render/renderer.hpp"
#include "ccsim/scenario/load.hpp"
#include "ccsim/figures/plots.hpp"
#include "ccsim/scene/scene_builder.hpp"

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
  bool memory = true, e2e_runs = true;
  std::string aa = "fxaa";  // the scenario default (render.antialiasing)
  std::string look, scenario_file = "scenarios/demo/approach_joint_pd.yaml", data_dir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) n_frames = std::max(2, std::atoi(argv[++i]));
    else if (a == "--aa" && i + 1 < argc) aa = argv[++i];
    else if (a == "--look" && i + 1 < argc) look = argv[++i];
    else if (a == "--scenario" && i + 1 < argc) scenario_file = argv[++i];
    else if (a == "--data" && i + 1 < argc) data_dir = argv[++i];
    else if (a == "--skip-memory") memory = false;
    else if (a == "--skip-e2e") e2e_runs = false;
    else {
      std::fprintf(stderr, "usage: ccsim_render_bench [--frames N] [--aa fxaa|msaa|none] [--look plain|realistic] "
                           "[--scenario PATH] [--data DIR] [--skip-memory] [--skip-e2e]\n");
      return 2;
    }
  }
  if (aa != "fxaa" && aa != "msaa" && aa != "none") {
    std::fprintf(stderr, "--aa must be fxaa, msaa or none\n");
    return 2;
  }
  const fs::path src = CCSIM_SOURCE_DIR;
  const std::string exe = CCSIM_EXE;
  const fs::path tmp = fs::temp_directory_path() / ("ccsim_render_bench_" + std::to_string(getpid()));
  fs::create_directories(tmp);

  // A real scene: the demo scenario's chaser and target, caption and three live plot panels.
  std::vector<ccsim::scenario::Override> overrides;
  if (!look.empty()) overrides.push_back({"render.look=" + look});
  const auto loaded = ccsim::scenario::loadScenario((src / scenario_file).string(), overrides);
  const auto& sc = loaded.scenario;
  ccsim::plant::Plant plant(ccsim::plant::describe(sc));
  ccsim::figures::TelemetryStore store({"t_s", "contact_force_N", "contact_force_desired_N", "attitude_error_deg",
                                    "tau1_Nm", "tau2_Nm", "tau3_Nm"});
  for (int i = 0; i < 1200; ++i) {
    const double t = i * 0.01;
    store.add({t, t > 6 ? 5 + std::sin(t * 9) : 0.0, t > 6 ? 5.0 : 0.0, 3 * std::sin(t / 2), std::sin(t), std::cos(t),
               0.2 * t});
  }
  ccsim::render::RendererConfig rc;
  rc.width = 1280;
  rc.height = 720;
  rc.msaa_samples = aa == "msaa" ? 4 : 0;
  rc.fxaa = aa == "fxaa";
  rc.fps = 30;
  const fs::path data = data_dir.empty() ? src : fs::path(data_dir);  // shaders and meshes (A/B runs of shader edits)
  rc.shader_dir = (data / "shaders").string();
  rc.mesh_dir = (data / "assets/meshes").string();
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
    auto scene = ccsim::scene::buildScene(sc, st, {"ccsim bench", "t = " + std::to_string(t), "controller: joint_pd",
                                                 "phase: contact"});
    const std::array<std::array<double, 4>, 3> rects{{{0.66, 0.03, 0.32, 0.3}, {0.66, 0.35, 0.32, 0.28},
                                                      {0.66, 0.65, 0.32, 0.32}}};
    const char* kinds[] = {"force", "attitude_error", "joint_torques"};
    for (int p = 0; p < 3; ++p) {
      ccsim::figures::PanelOptions o;
      o.t_end_s = t;
      auto panel = ccsim::figures::makePanel(kinds[p], store, o);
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

  // Encoding, on equal terms: the in-process VideoWriter and the ffmpeg CLI encode the same raw RGBA frames
  // with the same settings (libx264 veryfast, crf 20, 1 thread, yuv420p, BT.709), each for all N frames and
  // for 1 frame. The difference, over N - 1, is the cost of a frame without start-up (the CLI's process
  // start, its reading of the file, both encoders' open and flush), which is what the ratio compares.
  auto writeRaw = [&](const fs::path& path, std::size_t count) {
    std::ofstream raw(path, std::ios::binary);
    for (std::size_t i = 0; i < count; ++i)
      raw.write(reinterpret_cast<const char*>(frames[i].rgba.data()), static_cast<std::streamsize>(frames[i].rgba.size()));
  };
  writeRaw(tmp / "frames.rgba", frames.size());
  writeRaw(tmp / "one.rgba", 1);
  auto inProcess = [&](std::size_t count) {
    ccsim::render::VideoConfig vc;
    vc.width = 1280;
    vc.height = 720;
    vc.fps = 30;
    vc.crf = 20;
    vc.preset = "veryfast";
    vc.threads = 1;
    const auto t0 = Clock::now();
    ccsim::render::VideoWriter w((tmp / "bench.mp4").string(), vc);
    for (std::size_t i = 0; i < count; ++i) w.addFrame(frames[i]);
    w.finish();
    return msSince(t0) / 1000.0;
  };
  auto cli = [&](const fs::path& raw) {
    const std::string cmd = "ffmpeg -nostdin -loglevel error -y -f rawvideo -pix_fmt rgba -s 1280x720 -r 30 -i '" +
                            raw.string() +
                            "' -c:v libx264 -preset veryfast -crf 20 -threads 1 -pix_fmt yuv420p "
                            "-color_primaries bt709 -color_trc bt709 -colorspace bt709 '" +
                            (tmp / "cli.mp4").string() + "'";
    const ChildRun c = runChild(cmd);
    if (c.status != 0) std::fprintf(stderr, "ffmpeg CLI failed (status %d): %s\n", c.status, cmd.c_str());
    return c.wall_s;
  };
  std::vector<double> in_n, in_1, cli_n, cli_1;
  for (int rep = 0; rep < 5; ++rep) {
    in_n.push_back(inProcess(frames.size()));
    in_1.push_back(inProcess(1));
    cli_n.push_back(cli(tmp / "frames.rgba"));
    cli_1.push_back(cli(tmp / "one.rgba"));
  }
  const double n = static_cast<double>(frames.size());
  const double in_frame_ms = 1000.0 * (median(in_n) - median(in_1)) / (n - 1);
  const double cli_frame_ms = 1000.0 * (median(cli_n) - median(cli_1)) / (n - 1);
  frames.clear();
  frames.shrink_to_fit();

  // ccsim run end to end: the paper's fig5b case with its 30 fps video, fig8 and plots (the README's main job),
  // and the same run without rendering, alternated three times.
  const std::string fig5b = "'" + exe + "' run '" + (src / "scenarios/paper/fig5b_ccc_nonideal.yaml").string() +
                            "' --quiet --force --set render.antialiasing=" + aa;
  std::vector<double> e2e_s, nr_s;
  int e2e_status = 0;
  double sim_s = 14.0;
  if (e2e_runs) {
    sim_s = ccsim::scenario::loadScenario((src / "scenarios/paper/fig5b_ccc_nonideal.yaml").string(), {})
                .scenario.simulation.duration_s;
    for (int rep = 0; rep < 3; ++rep) {
      const ChildRun r = runChild(fig5b + " --out '" + (tmp / "e2e").string() + "'");
      e2e_status |= r.status;
      e2e_s.push_back(r.wall_s);
      const ChildRun q = runChild(fig5b + " --no-render --out '" + (tmp / "e2e_nr").string() + "'");
      e2e_status |= q.status;
      nr_s.push_back(q.wall_s);
    }
  }

  // Peak memory at 1280x720 with every output but snapshots (video, fig8, plots), 30 s against 300 s.
  ChildRun m30, m300;
  if (memory) {
    const std::string mem = "'" + exe + "' run '" + (src / "scenarios/demo/approach_joint_pd.yaml").string() +
                            "' --quiet --force --set outputs.snapshot_every_frames=0 --set render.antialiasing=" + aa;
    m30 = runChild(mem + " --set simulation.duration_s=30 --out '" + (tmp / "m30").string() + "'");
    m300 = runChild(mem + " --set simulation.duration_s=300 --out '" + (tmp / "m300").string() + "'");
  }
  fs::remove_all(tmp);

  auto fps = [](double ms) { return ms > 0 ? 1000.0 / ms : 0.0; };
  const ccsim::render::ContextInfo& info = renderer.info();
  std::printf("renderer: %s, anti-aliasing %s (%d MSAA samples), 1280x720, %d frames, LP_NUM_THREADS=%s\n\n",
              info.renderer.c_str(), aa.c_str(), info.samples, n_frames,
              std::getenv("LP_NUM_THREADS") ? std::getenv("LP_NUM_THREADS") : "(default)");
  std::printf("| stage | median ms/frame | fps |\n|---|---|---|\n");
  std::printf("| scene (shadow pass + table + bodies + path) | %.2f | %.1f |\n", median(scene_ms), fps(median(scene_ms)));
  std::printf("| anti-aliasing pass + overlay (caption + 3 plot panels) | %.2f | %.1f |\n", median(overlay_ms),
              fps(median(overlay_ms)));
  std::printf("| readback | %.2f | %.1f |\n", median(readback_ms), fps(median(readback_ms)));
  std::printf("| render total | %.2f | %.1f |\n", median(total_ms), fps(median(total_ms)));
  std::printf("| PNG write (zlib 1, SUB) | %.2f | %.1f |\n", median(png_ms), fps(median(png_ms)));
  std::printf("| H.264 encode in-process, per frame without start-up | %.2f | %.1f |\n", in_frame_ms, fps(in_frame_ms));
  std::printf("| ffmpeg CLI, same raw frames and settings, per frame without start-up | %.2f | %.1f |\n\n",
              cli_frame_ms, fps(cli_frame_ms));
  std::printf("encode per frame, in-process / CLI: %.2f (whole runs of %d frames: in-process %.3f s, CLI %.3f s; "
              "1 frame: %.3f s, %.3f s; medians of 5)\n",
              in_frame_ms / cli_frame_ms, n_frames, median(in_n), median(cli_n), median(in_1), median(cli_1));
  if (e2e_runs)
    std::printf("ccsim run fig5b_ccc_nonideal end to end (%.0f s simulated, %.0f frames at 1280x720, video + fig8 + "
                "plots): median %.2f s wall (runs %.2f, %.2f, %.2f; status %d) = %.2fx real time; --no-render "
                "median %.2f s\n",
                sim_s, sim_s * 30, median(e2e_s), e2e_s[0], e2e_s[1], e2e_s[2], e2e_status, sim_s / median(e2e_s),
                median(nr_s));
  if (memory)
    std::printf("peak RSS of ccsim run (demo scenario), 1280x720 video + fig8 + plots: 30 s %.1f MiB (status %d), "
                "300 s %.1f MiB (status %d): ratio %.3f\n",
                m30.max_rss_mib, m30.status, m300.max_rss_mib, m300.status,
                m300.max_rss_mib / std::max(m30.max_rss_mib, 1e-9));
  return 0;
}
