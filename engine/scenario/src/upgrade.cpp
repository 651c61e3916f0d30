// An effective scenario written by an earlier ccsim, read as that run was made: keys that moved or were renamed
// since are put where they are now, and keys added since get the value that reproduces the run.
#include <utility>
#include <vector>

#include "ccsim/scenario/load.hpp"

namespace ccsim::scenario {

void upgradeEffective(Node& effective) {
  if (!effective.isMap()) return;
  if (Node* out = effective.find("outputs"); out != nullptr && out->isMap()) {
    Node* times = out->find("fig8_times_s");
    Node* fig8 = out->find("fig8");
    if (times != nullptr && (fig8 == nullptr || fig8->isScalar())) {
      Node section;
      section.kind = Node::Kind::Map;
      section.origin = section.key_origin = fig8 != nullptr ? fig8->origin : times->origin;
      if (fig8 != nullptr) section.set("enabled", *fig8);
      section.set("panel_times_s", *times);
      out->erase("fig8_times_s");
      out->set("fig8", std::move(section));
    }
  }
  // controller.capture.stabilised_speed_mps and stabilised_rate_dps were the bands of capture.stabilised_time_s;
  // they are metrics.capture.settled_speed_mps and settled_rate_dps now (the rest of metrics: its defaults).
  std::vector<std::pair<std::string, Node>> moved;  // taken out first: adding `metrics` may move `controller`
  if (Node* ctl = effective.find("controller"); ctl != nullptr && ctl->isMap()) {
    if (Node* cap = ctl->find("capture"); cap != nullptr && cap->isMap()) {
      for (const auto& [from, to] : {std::pair{"stabilised_speed_mps", "settled_speed_mps"},
                                     std::pair{"stabilised_rate_dps", "settled_rate_dps"}}) {
        if (const Node* value = cap->find(from); value != nullptr) {
          moved.emplace_back(to, *value);
          cap->erase(from);
        }
      }
    }
  }
  for (auto& [to, value] : moved) {
    Node map;
    map.kind = Node::Kind::Map;
    map.origin = map.key_origin = value.origin;
    Node* metrics = effective.find("metrics");
    if (metrics == nullptr) metrics = &effective.set("metrics", map);
    if (!metrics->isMap()) break;
    Node* mc = metrics->find("capture");
    if (mc == nullptr) mc = &metrics->set("capture", map);
    if (mc->isMap() && mc->find(to) == nullptr) mc->set(to, std::move(value));
  }
  if (Node* render = effective.find("render"); render != nullptr && render->isMap() && render->find("look") == nullptr) {
    Node plain;
    plain.kind = Node::Kind::Scalar;
    plain.scalar = "plain";
    plain.origin = plain.key_origin = render->origin;
    render->set("look", std::move(plain));
  }
}

}  // namespace ccsim::scenario
