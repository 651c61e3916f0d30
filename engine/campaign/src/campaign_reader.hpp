#pragma once
// Reads a campaign file's parts with every problem recorded (file:line: key: message) rather than thrown, so that
// one pass reports them all (campaign.cpp's loadCampaign; docs/campaigns.md, "Dispersions").
#include <string>
#include <vector>

#include "campaign_keys.hpp"
#include "ccsim/campaign/campaign.hpp"

namespace ccsim::campaign::detail {

class CampaignReader {
 public:
  std::vector<std::string> errors;

  void fail(const scenario::Origin& o, const std::string& key, const std::string& what) {
    errors.push_back(scenario::diagnostic(o, key, what));
  }
  // parent.name, a finite number (false, with the problem recorded, otherwise).
  bool number(const scenario::Node* parent, const std::string& name, const std::string& path, double& out);
  // Every key of the map `m` is one of `keys`.
  void known(const scenario::Node& m, const std::string& path, const std::vector<std::string>& keys);
  // parent.name: {min: A, max: B}, finite, A <= B.
  bool bounds(const scenario::Node& parent, const std::string& name, const std::string& path, double& lo, double& hi);
  // One dispersion: `spec` is the value written under dispersions.KEY; a valid one joins c.dispersions.
  void dispersion(Campaign& c, const std::string& key, const scenario::Node& spec, const scenario::Origin& where);

 private:
  void polar(Campaign& c, Dispersion d, const std::string& kp, const scenario::Node& spec, const KeyInfo& info);
  // One kind each: false when the dispersion is to be dropped; [lo, hi] the draws' support, in the key's units.
  bool uniform(const scenario::Node* u, const std::string& kp, Dispersion& d, double& lo, double& hi);
  bool normal(const scenario::Node* n, const std::string& kp, Dispersion& d, double& lo, double& hi);
  bool choice(const scenario::Node* ch, const std::string& kp, const KeyInfo& info, Dispersion& d, double& lo,
              double& hi);
};

}  // namespace ccsim::campaign::detail
