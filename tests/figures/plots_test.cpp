// The telemetry store behind the plots, panels with absent columns, live panels, the SVG figures and the automatic
// times of Fig. 8. GL-free: no renderer is started.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "ccsim/figures/plot_svg.hpp"
#include "ccsim/figures/plots.hpp"

namespace ccsim::sim {
using figures::Fig8Times;
using figures::FigureOptions;
using figures::PanelOptions;
using figures::TelemetryStore;
using figures::fig8Times;
using figures::figureKinds;
using figures::makePanel;
using figures::paperFigures;
using figures::plotColumns;
using figures::plotsSvg;
namespace {

TelemetryStore store(const std::vector<std::string>& cols, int rows,
                     const std::function<std::vector<double>(double)>& row_at) {
  TelemetryStore st(cols);
  for (int i = 0; i < rows; ++i) st.add(row_at(i * 0.01));
  return st;
}

TEST(Plots, PanelsLookColumnsUpByName) {
  const auto st = store({"t_s", "contact_force_N", "tau1_Nm", "tau2_Nm", "tau_rw1_Nm"}, 300,
                        [](double t) { return std::vector<double>{t, t > 1 ? 2.0 : 0.0, t, -t, 0.5}; });
  const auto force = makePanel("force", st, {});
  ASSERT_EQ(force.series.size(), 1u);  // measured and f_d are not logged here: skipped
  EXPECT_EQ(force.series[0].label, "true");
  EXPECT_EQ(force.series[0].x.size(), 300u);
  EXPECT_FLOAT_EQ(force.series[0].y.back(), 2.0f);
  const auto joints = makePanel("joint_torques", st, {});
  ASSERT_EQ(joints.series.size(), 2u);
  EXPECT_EQ(joints.series[1].label, "joint 2");
  EXPECT_EQ(makePanel("wheel_torques", st, {}).series.size(), 1u);
  EXPECT_EQ(makePanel("ee_error", st, {}).series.size(), 0u);
  EXPECT_NE(makePanel("ee_error", st, {}).no_data_text.find("ee_error_x_m"), std::string::npos);
  EXPECT_THROW(makePanel("nonsense", st, {}), std::invalid_argument);
}

TEST(Plots, LivePanelStopsAtTheFrameTimeAndKeepsItsWindow) {
  const auto st = store({"t_s", "attitude_error_deg"}, 1000, [](double t) { return std::vector<double>{t, t}; });
  PanelOptions o;
  o.t_end_s = 5.0;
  o.window_s = 2.0;
  o.stride = 7;
  const auto p = makePanel("attitude_error", st, o);
  ASSERT_FALSE(p.series[0].x.empty());
  EXPECT_LE(p.series[0].x.back(), 5.0f + 1e-6f);
  EXPECT_GE(p.series[0].x.front(), 3.0f - 1e-6f);
  EXPECT_NEAR(p.series[0].x.back(), 5.0f, 1e-5f);  // ends at the newest row
  EXPECT_DOUBLE_EQ(p.x_min, 3.0);
  EXPECT_DOUBLE_EQ(p.x_max, 5.0);
  o.t_end_s = 0.5;  // early: the window starts at 0
  EXPECT_DOUBLE_EQ(makePanel("attitude_error", st, o).x_min, 0.0);
}

TEST(Plots, PaperFiguresHaveTheirPanels) {
  const auto st = store({"t_s", "attitude_error_deg"}, 10, [](double t) { return std::vector<double>{t, t}; });
  const auto figs = paperFigures(st, 1600, 1000, 24);
  ASSERT_EQ(figs.size(), 3u);
  EXPECT_EQ(figs[0].file, "force.png");
  EXPECT_EQ(figs[1].panels.size(), 4u);
  EXPECT_EQ(figs[2].panels.size(), 2u);
  for (const auto& f : figs)
    for (const auto& p : f.panels) {
      EXPECT_GE(p.x_px, 0);
      EXPECT_LE(p.x_px + p.width_px, 1600.5f);
      EXPECT_LE(p.y_px + p.height_px, 1000.5f);
    }
}

TEST(Fig8, TimesFromPhaseThenForceThenFallback) {
  // phase: contact from 4 s to 8 s.
  auto with_phase = store({"t_s", "contact_force_N", "phase"}, 1000, [](double t) {
    return std::vector<double>{t, t > 5 ? 1.0 : 0.0, (t >= 4 && t < 8) ? 1.0 : 0.0};
  });
  Fig8Times r = fig8Times(with_phase, 10);
  EXPECT_EQ(r.source, "phase");
  EXPECT_NEAR(r.t_s[1], 2.0, 0.011);
  EXPECT_NEAR(r.t_s[2], 6.0, 0.011);
  auto with_force = store({"t_s", "contact_force_N"}, 1000, [](double t) {
    return std::vector<double>{t, t > 3 ? 5.0 - std::fabs(t - 6) : 0.0};
  });
  r = fig8Times(with_force, 10);
  EXPECT_EQ(r.source, "contact_force_N");
  EXPECT_NEAR(r.t_s[1], 1.5, 0.011);
  EXPECT_NEAR(r.t_s[2], 6.0, 0.011);  // the largest force
  auto none = store({"t_s", "contact_force_N"}, 100, [](double t) { return std::vector<double>{t, 0.0}; });
  r = fig8Times(none, 12);
  EXPECT_EQ(r.source, "fallback");
  EXPECT_EQ(r.t_s, (std::array<double, 3>{0, 6, 12}));
}

// Taking every stride-th row would leave fig5a's live panel at 10.5 s flat at zero although the run touched at
// 9.86 s with 0.56 N. Each bucket of `stride` rows gives its lowest and highest row: a one-row spike between the
// sample rows is drawn, at every frame after it, and the points stay at fixed rows (no flicker).
TEST(Plots, LivePanelsKeepAOneRowSpike) {
  const int spike_row = 704;  // not a multiple of the stride
  const auto st = store({"t_s", "contact_force_N"}, 3000, [](double t) {
    return std::vector<double>{t, std::lround(t * 100) == spike_row ? 0.56 : 0.0};
  });
  PanelOptions o;
  o.stride = 13;
  std::vector<float> previous_x;
  for (const double t_end : {7.10, 9.0, 12.0, 29.99}) {
    o.t_end_s = t_end;
    const auto p = makePanel("force", st, o);
    ASSERT_EQ(p.series.size(), 1u);
    const auto& s = p.series[0];
    EXPECT_EQ(*std::max_element(s.y.begin(), s.y.end()), 0.56f) << "t_end " << t_end;
    EXPECT_LE(s.x.size(), 2 * (static_cast<std::size_t>(t_end * 100) / 13 + 1) + 1);
    for (std::size_t i = 1; i < s.x.size(); ++i) EXPECT_LT(s.x[i - 1], s.x[i]);
    // The points of an earlier frame, but its newest bucket's, are the first points of a later frame's.
    if (!previous_x.empty()) {
      const std::size_t stable = previous_x.size() - 3;
      EXPECT_TRUE(std::equal(previous_x.begin(), previous_x.begin() + static_cast<long>(stable), s.x.begin()));
    }
    previous_x = s.x;
  }
}

// The figures as SVG, zoomed on a window, with plain titles. The SVG draws the panels' own series: the
// points of a series inside the window, one polyline a finite run, labels escaped.
TEST(Plots, FiguresAsSvgWithAWindowAndPlainTitles) {
  const auto st = store({"t_s", "contact_force_N", "attitude_error_deg"}, 2000, [](double t) {
    return std::vector<double>{t, (t > 9.5 && t < 9.6) ? 3.0 : 0.0, t < 5 ? NAN : 0.1 * t};
  });
  FigureOptions fo;
  fo.window_s = {9.0, 11.0};
  fo.paper_titles = false;
  const auto figs = paperFigures(st, 1600, 1000, 24, fo);
  EXPECT_EQ(figs[0].title.find("Fig"), std::string::npos) << figs[0].title;
  const auto& force = figs[0].panels[0];
  EXPECT_DOUBLE_EQ(force.x_min, 9.0);
  EXPECT_DOUBLE_EQ(force.x_max, 11.0);
  ASSERT_FALSE(force.series.empty());
  for (const float x : force.series[0].x) {
    EXPECT_GE(x, 9.0f - 1e-4f);
    EXPECT_LE(x, 11.0f + 1e-4f);
  }
  EXPECT_EQ(*std::max_element(force.series[0].y.begin(), force.series[0].y.end()), 3.0f);
  EXPECT_NE(paperFigures(st, 1600, 1000, 24)[0].title.find("Figs. 4/5"), std::string::npos);  // the default

  plot::Panel p = force;
  p.series[0].label = "a<b & c";
  const std::string svg = plotsSvg({p}, 1600, 1000, 24, "Contact <force>");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("Contact &lt;force&gt;"), std::string::npos);
  EXPECT_NE(svg.find("a&lt;b &amp; c"), std::string::npos);
  EXPECT_NE(svg.find(">10.0<"), std::string::npos);  // an x tick inside the window
  EXPECT_EQ(svg.find(">8.8<"), std::string::npos);   // none outside
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = svg.find(what); at != std::string::npos; at = svg.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<polyline"), p.series.size());
  EXPECT_EQ(count("<svg"), count("</svg>"));
  EXPECT_EQ(count("<g"), count("</g>"));
  // A series broken by NaN (the attitude before 5 s) is one polyline a finite run.
  plot::Panel att = paperFigures(st, 1600, 1000, 24)[1].panels[3];
  ASSERT_EQ(att.series.size(), 1u);
  att.series[0].y[att.series[0].y.size() / 2] = NAN;
  const std::string svg2 = plotsSvg({att}, 800, 500, 16, "");
  std::size_t lines = 0;
  for (std::size_t at = svg2.find("<polyline"); at != std::string::npos; at = svg2.find("<polyline", at + 1)) ++lines;
  EXPECT_EQ(lines, 2u);
}

// Memory: the store holds only the columns its plots read, so a long run holds 16 of fig5b's 53 columns.
TEST(Plots, TheStoreKeepsOnlyThePlottedColumns) {
  const std::vector<std::string> all{"t_s", "phase", "q1_rad", "contact_force_N", "tau1_Nm", "tau2_Nm", "tau_rw1_Nm",
                                     "attitude_error_deg", "ee_x_m"};
  EXPECT_EQ(plotColumns(all, {"joint_torques"}),
            (std::vector<std::string>{"t_s", "phase", "contact_force_N", "tau1_Nm", "tau2_Nm"}));
  const auto keep = plotColumns(all, figureKinds());
  EXPECT_EQ(keep, (std::vector<std::string>{"t_s", "phase", "contact_force_N", "tau1_Nm", "tau2_Nm", "tau_rw1_Nm",
                                            "attitude_error_deg"}));
  TelemetryStore st(all, keep, 4);
  st.add({1, 0, 9, 2, 3, 4, 5, 6, 7});
  EXPECT_EQ(st.names(), keep);
  EXPECT_EQ(st.column("q1_rad"), nullptr);
  EXPECT_EQ(st.last("tau2_Nm", 0), 4.0);
  EXPECT_EQ(st.last("attitude_error_deg", 0), 6.0);
  EXPECT_EQ(makePanel("joint_torques", st, {}).series.size(), 2u);
}

// Memory: drawing every telemetry row would make a run's peak memory grow with its duration (+15.7 MB for 28 s more
// of fig5b). With max_points a series is cut to the lowest and highest row of each of max_points / 2 runs:
// bounded, in time order, and the extrema kept (a 1-row spike survives).
TEST(Plots, LongSeriesAreDecimatedKeepingTheirExtrema) {
  const int rows = 100000;
  const auto st = store({"t_s", "contact_force_N"}, rows, [](double t) {
    const bool spike = std::fabs(t - 555.55) < 0.005;  // one row
    return std::vector<double>{t, spike ? 50.0 : std::sin(t), };
  });
  PanelOptions o;
  o.max_points = 400;
  const auto p = makePanel("force", st, o);
  ASSERT_FALSE(p.series.empty());
  const auto& s = p.series[0];
  EXPECT_LE(s.x.size(), 401u);  // two a run, and the newest row
  EXPECT_GE(s.x.size(), 200u);
  for (std::size_t i = 1; i < s.x.size(); ++i) EXPECT_LE(s.x[i - 1], s.x[i]) << i;
  float hi = -1e9f, lo = 1e9f;
  for (const float v : s.y) {
    hi = std::max(hi, v);
    lo = std::min(lo, v);
  }
  EXPECT_EQ(hi, 50.0f);                    // the spike
  EXPECT_NEAR(lo, -1.0f, 1e-4f);           // the sine's minimum
  EXPECT_EQ(makePanel("force", st, {}).series[0].x.size(), static_cast<std::size_t>(rows));  // off: every row
}

}  // namespace
}  // namespace ccsim::sim
