#include "ccsim/figures/plots.hpp"

#include <algorithm>
#include <cmath>
#include <regex>
#include <stdexcept>

namespace ccsim::figures {
namespace {

// Colour-blind friendly palette (Okabe-Ito-like), bright enough on dark and on white.
constexpr std::array<std::array<float, 4>, 6> kPalette{{{0.00f, 0.45f, 0.78f, 1},
                                                        {0.90f, 0.50f, 0.05f, 1},
                                                        {0.00f, 0.62f, 0.45f, 1},
                                                        {0.80f, 0.30f, 0.55f, 1},
                                                        {0.35f, 0.70f, 0.90f, 1},
                                                        {0.85f, 0.75f, 0.10f, 1}}};
constexpr std::array<float, 4> kBrightBlue{0.35f, 0.68f, 1.00f, 1};

struct SeriesDef {
  std::string column;
  std::string label;
  double scale = 1.0;
  bool dashed = false;
  int colour = 0;      // palette index; -1: the reference colour (f_d)
};

struct PanelDef {
  std::string title;
  std::string y_label;
  std::vector<SeriesDef> series;
};

// Every column whose name matches `pattern` (e.g. tau(\d+)_Nm), in column order, labelled by `label_fmt`
// with $1 replaced by the number.
std::vector<SeriesDef> numbered(const TelemetryStore& store, const std::string& pattern, const std::string& label) {
  std::vector<SeriesDef> out;
  const std::regex re(pattern);
  std::smatch m;
  for (const auto& name : store.names()) {
    if (!std::regex_match(name, m, re)) continue;
    std::string l = label;
    l.replace(l.find("$1"), 2, m[1].str());
    out.push_back({name, l, 1.0, false, static_cast<int>(out.size() % kPalette.size())});
  }
  return out;
}

PanelDef definition(const std::string& kind, const TelemetryStore& store) {
  if (kind == "force")
    return {"Contact force", "F (N)",
            {{"contact_force_N", "true", 1, false, 0},
             {"contact_force_measured_N", "measured", 1, false, 1},
             {"contact_force_desired_N", "desired f_d", 1, true, -1}}};
  if (kind == "ee_error")
    return {"EE position error", "error (mm)",
            {{"ee_error_x_m", "x", 1000, false, 0}, {"ee_error_y_m", "y", 1000, false, 1}}};
  if (kind == "ee_error_x") return {"EE x error", "e_x (mm)", {{"ee_error_x_m", "", 1000, false, 0}}};
  if (kind == "ee_error_y") return {"EE y error", "e_y (mm)", {{"ee_error_y_m", "", 1000, false, 0}}};
  if (kind == "ee_angle_error")
    return {"EE orientation error", "e_angle (deg)", {{"ee_error_angle_deg", "", 1, false, 0}}};
  if (kind == "attitude_error")
    return {"Spacecraft attitude error", "e_att (deg)", {{"attitude_error_deg", "", 1, false, 0}}};
  if (kind == "joint_torques")
    return {"Joint torques", "torque (N m)", numbered(store, R"(tau(\d+)_Nm)", "joint $1")};
  if (kind == "wheel_torques")
    return {"Reaction-wheel torque", "torque (N m)", numbered(store, R"(tau_rw(\d+)_Nm)", "wheel $1")};
  throw std::invalid_argument("unknown plot panel '" + kind + "'");
}

}  // namespace

TelemetryStore::TelemetryStore(std::vector<std::string> columns, const std::vector<std::string>& keep,
                               std::size_t expected_rows) {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (!keep.empty() && std::find(keep.begin(), keep.end(), columns[i]) == keep.end()) continue;
    names_.push_back(std::move(columns[i]));
    source_.push_back(i);
  }
  data_.resize(names_.size());
  for (auto& d : data_) d.reserve(expected_rows);
}

void TelemetryStore::add(const std::vector<double>& row) {
  for (std::size_t i = 0; i < data_.size(); ++i)
    data_[i].push_back(source_[i] < row.size() ? static_cast<float>(row[source_[i]]) : NAN);
  ++rows_;
}

std::vector<std::string> figureKinds() {
  return {"force", "ee_error_x", "ee_error_y", "ee_angle_error", "attitude_error", "wheel_torques", "joint_torques"};
}

std::vector<std::string> plotColumns(const std::vector<std::string>& columns, const std::vector<std::string>& kinds) {
  const TelemetryStore names(columns, {}, 0);
  std::vector<std::string> wanted{"t_s", "phase", "contact_force_N", "gripper_state"};  // gripper_state: Fig. 8's (d)
  for (const auto& k : kinds)
    for (const auto& sd : definition(k, names).series) wanted.push_back(sd.column);
  std::vector<std::string> out;
  for (const auto& c : columns)
    if (std::find(wanted.begin(), wanted.end(), c) != wanted.end()) out.push_back(c);
  return out;
}

const std::vector<float>* TelemetryStore::column(const std::string& name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  return it == names_.end() ? nullptr : &data_[static_cast<std::size_t>(it - names_.begin())];
}

double TelemetryStore::last(const std::string& name, double fallback) const {
  const auto* c = column(name);
  return (c == nullptr || c->empty()) ? fallback : static_cast<double>(c->back());
}

plot::Panel makePanel(const std::string& kind, const TelemetryStore& store, const PanelOptions& o) {
  const PanelDef def = definition(kind, store);
  plot::Panel p;
  p.title = o.title_prefix + def.title;
  p.y_label = def.y_label;
  p.x_label = "t (s)";
  p.theme = o.theme;
  const auto* t = store.column("t_s");
  std::size_t end = 0, begin = 0;
  if (t != nullptr) {
    end = static_cast<std::size_t>(std::upper_bound(t->begin(), t->end(), static_cast<float>(o.t_end_s)) - t->begin());
    if (o.t_begin_s > -1e300)
      begin = static_cast<std::size_t>(std::lower_bound(t->begin(), t->begin() + static_cast<long>(end),
                                                        static_cast<float>(o.t_begin_s)) - t->begin());
    if (o.window_s > 0) {
      const float from = static_cast<float>(o.t_end_s - o.window_s);
      begin = std::max(begin, static_cast<std::size_t>(std::lower_bound(t->begin(), t->begin() + static_cast<long>(end), from) -
                                                       t->begin()));
      p.x_min = std::max(0.0, o.t_end_s - o.window_s);  // the axis starts at 0 until the window is full
      p.x_max = p.x_min + o.window_s;
    }
  }
  const std::size_t stride = std::max<std::size_t>(1, o.stride);
  begin = (begin + stride - 1) / stride * stride;  // fixed row indices: the curve does not flicker as it grows
  std::vector<std::string> missing;
  for (const auto& sd : def.series) {
    const auto* y = store.column(sd.column);
    if (y == nullptr || t == nullptr) {
      missing.push_back(sd.column);
      continue;
    }
    plot::Series s;
    s.label = sd.label;
    s.dashed = sd.dashed;
    s.color_rgba = sd.colour < 0 ? (o.theme == plot::Theme::Dark ? std::array<float, 4>{0.92f, 0.92f, 0.95f, 1}
                                                                        : std::array<float, 4>{0.15f, 0.15f, 0.18f, 1})
                                 : kPalette[static_cast<std::size_t>(sd.colour)];
    if (o.theme == plot::Theme::Dark && sd.colour == 0) s.color_rgba = kBrightBlue;
    s.width_px = o.theme == plot::Theme::Light ? 2.5f : 2.0f;
    // The lowest and highest of rows from, from + step, ... < to, in time order (one point if they are the same row).
    auto extrema = [&](std::size_t from, std::size_t to, std::size_t step) {
      std::size_t lo = from, hi = from;
      for (std::size_t i = from; i < to; i += step) {
        if ((*y)[i] < (*y)[lo]) lo = i;
        if ((*y)[i] > (*y)[hi]) hi = i;
      }
      const std::size_t first = std::min(lo, hi), second = std::max(lo, hi);
      s.x.push_back((*t)[first]);
      s.y.push_back(static_cast<float>((*y)[first] * sd.scale));
      if (second != first) {
        s.x.push_back((*t)[second]);
        s.y.push_back(static_cast<float>((*y)[second] * sd.scale));
      }
    };
    const std::size_t n_rows = end > begin ? (end - begin + stride - 1) / stride : 0;
    if (o.max_points >= 2 && n_rows > o.max_points) {
      // Min/max decimation: max_points / 2 runs of the strided rows (the last row follows below).
      const std::size_t runs = o.max_points / 2;
      for (std::size_t r = 0; r < runs; ++r)
        extrema(begin + (n_rows * r / runs) * stride, std::min(end, begin + (n_rows * (r + 1) / runs) * stride),
                stride);
    } else {
      // Buckets of `stride` rows at fixed indices (every row when stride is 1); the newest bucket may be partial.
      for (std::size_t from = begin; from < end; from += stride) extrema(from, std::min(end, from + stride), 1);
    }
    // Always end at the newest row, so the live curve reaches "now".
    if (end > begin && (s.x.empty() || s.x.back() != (*t)[end - 1])) {
      s.x.push_back((*t)[end - 1]);
      s.y.push_back(static_cast<float>((*y)[end - 1] * sd.scale));
    }
    p.series.push_back(std::move(s));
  }
  if (p.series.empty()) {
    std::string cols;
    for (const auto& m : missing) cols += (cols.empty() ? "" : ", ") + m;
    p.no_data_text = def.series.empty() ? "no data: no matching columns logged" : "no data: " + cols + " not logged";
  }
  return p;
}

std::vector<Figure> paperFigures(const TelemetryStore& store, int width_px, int height_px, float font_px,
                                 const FigureOptions& fo) {
  const float W = static_cast<float>(width_px), H = static_cast<float>(height_px);
  const float margin = std::round(font_px * 0.8f);
  const float header = std::round(font_px * 2.2f);
  auto layout = [&](Figure& f, const std::vector<std::string>& kinds, int cols) {
    const int rows = static_cast<int>((kinds.size() + static_cast<std::size_t>(cols) - 1) / static_cast<std::size_t>(cols));
    const float cw = (W - margin * static_cast<float>(cols + 1)) / static_cast<float>(cols);
    const float ch = (H - header - margin * static_cast<float>(rows)) / static_cast<float>(rows);
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      PanelOptions o;
      o.theme = plot::Theme::Light;
      o.max_points = 2 * static_cast<std::size_t>(std::ceil(cw));  // two a pixel column: a bounded draw, extrema kept
      if (fo.window_s.size() == 2) {
        o.t_begin_s = fo.window_s[0];
        o.t_end_s = fo.window_s[1];
      }
      if (kinds.size() > 1) o.title_prefix = std::string("(") + static_cast<char>('a' + i) + ") ";
      plot::Panel p = makePanel(kinds[i], store, o);
      const int r = static_cast<int>(i) / cols, c = static_cast<int>(i) % cols;
      p.x_px = margin + static_cast<float>(c) * (cw + margin);
      p.y_px = header + static_cast<float>(r) * (ch + margin);
      p.width_px = cw;
      p.height_px = ch;
      if (fo.window_s.size() == 2) {
        p.x_min = fo.window_s[0];
        p.x_max = fo.window_s[1];
      }
      f.panels.push_back(std::move(p));
    }
  };
  std::vector<Figure> figs(3);
  figs[0].file = "force.png";
  figs[0].title = fo.paper_titles ? "Figs. 4/5: contact force (true, measured) and desired force f_d"
                                  : "Contact force (true, measured) and desired force f_d";
  layout(figs[0], {"force"}, 1);
  figs[1].file = "errors.png";
  figs[1].title = fo.paper_titles ? "Fig. 6: end-effector pose errors (a-c) and spacecraft attitude error (d)"
                                  : "End-effector pose errors (a-c) and spacecraft attitude error (d)";
  layout(figs[1], {"ee_error_x", "ee_error_y", "ee_angle_error", "attitude_error"}, 2);
  figs[2].file = "torques.png";
  figs[2].title = fo.paper_titles ? "Fig. 7: reaction-wheel and joint torques" : "Reaction-wheel and joint torques";
  layout(figs[2], {"wheel_torques", "joint_torques"}, 1);
  return figs;
}

Fig8Times fig8Times(const TelemetryStore& store, double duration_s) {
  Fig8Times r;
  const auto* t = store.column("t_s");
  auto finish = [&](double t_contact, double t_c, const char* source) {
    r.t_s = {0.0, 0.5 * t_contact, t_c};
    r.source = source;
    return r;
  };
  if (t != nullptr && !t->empty()) {
    if (const auto* ph = store.column("phase")) {
      std::size_t first = ph->size(), last = ph->size();
      for (std::size_t i = 0; i < ph->size(); ++i) {
        if (first == ph->size()) {
          if ((*ph)[i] >= 0.5f) first = i;
        } else if ((*ph)[i] < 0.5f || (*ph)[i] >= 1.5f) {  // contact is phase 1 (2.. grasping, captured)
          last = i;
          break;
        }
      }
      if (first < ph->size()) {
        const double t0 = (*t)[first], t1 = (*t)[std::min(last, t->size()) - 1];
        return finish(t0, 0.5 * (t0 + t1), "phase");
      }
    }
    if (const auto* f = store.column("contact_force_N")) {
      std::size_t first = f->size(), peak = f->size();
      for (std::size_t i = 0; i < f->size(); ++i) {
        if ((*f)[i] > 0.0f) {
          if (first == f->size()) first = i;
          if (peak == f->size() || (*f)[i] > (*f)[peak]) peak = i;
        }
      }
      if (first < f->size()) return finish((*t)[first], (*t)[peak], "contact_force_N");
    }
  }
  r.t_s = {0.0, 0.5 * duration_s, duration_s};
  r.source = "fallback";
  return r;
}

}  // namespace ccsim::figures
