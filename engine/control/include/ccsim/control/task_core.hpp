#pragma once
// The dimension-generic core of the task-space laws (MBPD, impedance, CCC) on the reduced Euler-angle
// dynamics of eq. 34, M̄* d/dt v̄_cont + c̄* = J̄c*ᵀ Q_c + J̄e*ᵀ F_on_EE, for planar and spatial models alike:
//   e = z − z_d, ė = ż − ż_d (eq. 45),
//   u = z̈_d + M_d⁻¹ (−K_d ė − K_p e − F_ext + F_des) (eq. 40; the attitude rows without the force terms),
//   Q_contr = M̄* u + c̄* ± J̄e*ᵀ F_ext (eq. 38 with the compensation of docs/control.md points 5 and 16),
//   Q_c from J̄c*ᵀ Q_c = Q_contr (eq. 51: plain inverse when square, else minimum norm).
// With Cancel (or no force) the closed loop is exactly eq. 50, M_d ë + K_d ė + K_p e = −F_ext + F_des.
//
// Coordinates: z = [θ_b (nAngular), r_e (nLinear), θ_e (nAngular)], nControlled() in all; planar
// [θ_b, x_e, y_e, θ_e], spatial the model's ZYX Euler angles [φ, θ, ψ] of the base and the EE frame
// (docs/model.md) and the EE point in W. ż = v̄_cont = [θ̇_b, v_e, θ̇_e] (θ̇ = E⁻¹ ω). The angular error
// components are wrapped to (−π, π] (each Euler angle is 2π-periodic; keep the pitch away from ±90°).
// F_ext: the force (and moment, spatially) the EE exerts ON THE TARGET, in W, nTask() entries.
//
// Everything is sized in the constructor: no heap allocation per call.
#include <Eigen/Dense>

#include "ccsim/control/allocation.hpp"
#include "ccsim/control/gains.hpp"
#include "ccsim/model/model.hpp"

namespace ccsim::control {

// How eq. 38's contact-force term is applied. Cancel: + J̄e*ᵀ F_ext, which removes the contact force
// from the reduced dynamics as eq. 26 requires (the default). Literal: − J̄e*ᵀ F_ext as printed, which
// with F_ext the force on the target counts the contact force twice. None: no feed-forward.
enum class ForceCompensation { Cancel, Literal, None };

// The measured z and ż from a Data after computeReduced (or computeDynamics plus the Euler outputs) at the
// measured state: θ_b = d.theta_b, r_e = d.p_WE (its first nLinear entries), θ_e = d.theta_e;
// ż = [d.theta_b_dot, (J_e v_q) linear rows, d.theta_e_dot]. z, z_dot must have nControlled() entries.
void measuredTaskCoordinates(const model::Model& m, const model::Data& d, const Eigen::VectorXd& v_q,
                             Eigen::VectorXd& z, Eigen::VectorXd& z_dot);

class TaskCore {
 public:
  explicit TaskCore(const model::Model& m);

  // e, ė, u and Q_contr from the Data after computeReduced at the measured state. Vectors: z.. have
  // nControlled() entries, F_ext and F_des nTask() (F_ext is the force on the target; both are ignored
  // when force_feedback is false, as in MBPD). attitude: the gains on the θ_b rows; ee: on the x_e rows.
  void law(const model::Data& d, const Eigen::Ref<const Eigen::VectorXd>& z,
           const Eigen::Ref<const Eigen::VectorXd>& z_dot, const Eigen::Ref<const Eigen::VectorXd>& z_d,
           const Eigen::Ref<const Eigen::VectorXd>& z_d_dot, const Eigen::Ref<const Eigen::VectorXd>& z_d_ddot,
           const ImpedanceGains& attitude, const ImpedanceGains& ee, const Eigen::Ref<const Eigen::VectorXd>& F_ext,
           const Eigen::Ref<const Eigen::VectorXd>& F_des, bool force_feedback, ForceCompensation compensation);

  // Q_c = [τ_rw, τ] from the last law() (eq. 51). Multi-rate (docs/control.md point 11): on spacecraft ticks
  // all of Q_c is solved and τ_rw held; otherwise the EE rows are solved for τ with the held τ_rw.
  void allocate(const model::Data& d, bool spacecraft_tick);

  const Eigen::VectorXd& e() const { return e_; }
  const Eigen::VectorXd& eDot() const { return e_dot_; }
  const Eigen::VectorXd& u() const { return u_; }
  const Eigen::VectorXd& qContr() const { return q_contr_; }
  const Eigen::VectorXd& qC() const { return alloc_.qC(); }

 private:
  int na_, nl_, nt_, nc_;
  Eigen::VectorXd e_, e_dot_, u_, q_contr_;
  HeldWheelAllocator alloc_;
};

}  // namespace ccsim::control
