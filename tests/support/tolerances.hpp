// Every tolerance used by the tests, each with the reason for its size.
#pragma once

namespace mbgen::tol {

/// SLEEF's vectorised sin/cos (1.0-ulp, MBGEN_USE_SLEEF) against glibc's (< 1 ulp),
/// absolute on values in [-1, 1]: each is within 2.2e-16 of the exact value; 1e-15 is
/// a few ulp, while a wrong lane or a swapped sin and cos is O(1).
inline constexpr double kVectorisedTrig = 1e-15;

/// Two exact-arithmetic derivations evaluated in double through different
/// expression trees: only round-off separates them (relative).
inline constexpr double kSymbolicVsReference = 1e-12;

/// The emitted forward dynamics (world-frame CRBA, unpivoted L^T D L) against the
/// runtime's (body-frame CRBA and RNEA, Eigen LLT), relative to 1 + |qdd|_inf: both
/// are backward stable, so they differ by about eps cond(M). chinup14's cond(M) reaches
/// 9.4e4 at random states (light hand and slider bodies), so eps cond ~ 2e-11; the
/// largest difference seen there is 3.2e-12 (16 states), 30x below this limit. Also the
/// qdd of forward_dynamics_derivatives against forward_dynamics where the two factor
/// different forms of M (seen 2.3e-11 on chinup14, 4 states).
inline constexpr double kForwardDynamics = 1e-10;

/// Closed-form balance on noise-free data: a few roundings of O(1..1000) N and N m
/// terms (sums of ~10 products), so 1e-9 is ~1e4 ulp of the largest term.
inline constexpr double kExactTol = 1e-9;

/// Central-difference check of analytic accelerations, step h = 1e-4 s: the error
/// is O(h^2 * |d4x/dt4|) ~ 1e-8 * 1e3 plus roundoff eps*|x|/h^2 ~ 1e-8, so 1e-4.
inline constexpr double kFiniteDiffTol = 1e-4;

/// Step of the central differences that check first time derivatives along a
/// smooth motion (kinematics_test, kane_test).
inline constexpr double kFiniteDiffStep = 1e-5;

/// Those central differences, relative to 1 + |value|: the truncation error
/// h^2/6 |d3x/dt3| with |d3x/dt3| up to ~1e3 on the test trees (rates ~1 rad/s
/// over up to 8 bodies of ~1 m) is ~2e-8, round-off eps |x| / h ~ 1e-10; 1e-6
/// leaves a margin of 50, while a missing term (a Coriolis part) is O(1).
inline constexpr double kFirstDerivativeFd = 1e-6;

/// Step of the central differences that check a Jacobian of inverse dynamics
/// (differentiate_test), scaled by 1 + |x_k| per entry: near cbrt(eps) ~ 6e-6, where
/// truncation h^2/6 |d3tau/dq3| and round-off eps |tau| / h balance.
inline constexpr double kJacobianFdStep = 1e-5;

/// Those differences against the symbolic Jacobian, relative to 1 + |difference|:
/// truncation h^2/6 |d3tau/dq3| ~ 2e-11 * |d3tau/dq3| plus round-off eps |tau| / h
/// ~ 2e-11 |tau|, on |tau| up to ~1e3 N m; seen 4e-9 on chinup14 and 5.5e-8 on the
/// 28-dof random tree, while a missing chain-rule term is O(1) relative.
inline constexpr double kJacobianFd = 1e-6;

/// Route 1 against Winter's Table A.5 moments: the project target (N m, per joint and phase).
inline constexpr double kWinterMomentRms = 0.4;

/// Route 1 against Winter's Table A.5 forces (N): the tables print forces to 0.1 N
/// (rounding alone gives RMS 0.029 N) and the inputs are rounded too; a convention
/// error (sign, gravity, wrong segment) gives errors of order m g >= 7.8 N.
inline constexpr double kWinterForceRms = 0.1;

/// Route 2 (generated winter_leg) against Winter's Table A.5 moments (N m, per joint and
/// phase): the project target of issue 6. In the CoM-matched mode route 2 sees route 1's
/// inputs and equals it to round-off (0.14 N m, the COP rounding); a rigid model driven
/// by the markers instead misses Winter's CoMs by up to 10 mm (hip M in swing 1.15 N m).
inline constexpr double kRoute2MomentRms = 1.0;

/// Route 2 against Table A.5 forces (N, per joint and phase): the project target of
/// issue 6. The CoM-matched mode meets it as route 1 does (under 0.1 N); the marker mode
/// misses it by the shank mass times its CoM-acceleration error, 2.665 kg x 1.04 m/s^2.
inline constexpr double kRoute2ForceRms = 2.0;

/// Same arithmetic done in two orders (loader vs test): a few ulps of O(1) values.
inline constexpr double kRoundoff = 1e-12;

/// Python's 17-digit printout of a rotated inertia read back by strtod.
inline constexpr double kPrintedDigits = 1e-15;

/// Model files that state l/sqrt(12) to 12 significant digits.
inline constexpr double kTwelveDigits = 1e-10;

/// The value part of an Eigen::AutoDiffScalar evaluation of generated code against the
/// double call, relative to 1 + |tau|_inf: the same operations in the same order, so
/// equal unless a compiler fuses a*b + c into an FMA in one and not the other (clang's
/// -ffp-contract=on on an FMA target), a few ulp of the O(1e2..1e3) terms.
inline constexpr double kAutoDiffValue = 1e-13;

/// The same generated code evaluated in float instead of double: float's
/// epsilon 1.2e-7 times the few hundred roundings of a mass-matrix entry.
inline constexpr double kFloatVsDouble = 1e-5;

// numeric reference (rnea.hpp), planner and energy tests; relative errors
// are |a - b| / (1 + |b|) unless a test says otherwise

/// Two exact double algorithms (or an algorithm and a hand closed form) on
/// models of up to ~20 bodies: rounding accumulates over the tree depth; seen ~1e-14.
inline constexpr double kExact = 1e-12;

/// The double reference against itself in long double: a few ulps per body
/// over ~20 bodies, relative to the largest entry; seen below 2e-15.
inline constexpr double kDoubleRounding = 1e-14;

/// Central finite difference with step kFdStep of a smooth O(1) function:
/// truncation h^2 ~ 1e-10 plus rounding eps/h ~ 1e-11, times derivative sizes ~10.
inline constexpr double kFdStep = 1e-5;
inline constexpr double kFiniteDiff = 1e-7;

/// LQ plan boundary states: a closed-form polynomial evaluated at the ends after
/// one 2n x 2n Cholesky solve of the Gramian (condition number ~ 1e2 per unit time).
inline constexpr double kBoundary = 1e-12;

/// Step of the one-sided differences that look across a sectional plan's knot (s).
inline constexpr double kKnotStep = 1e-6;

/// The backward and forward differences of q (or qd) at a knot, step kKnotStep,
/// against each other: with qd (or qdd) continuous they differ by h/2 (|qdd| or
/// |d3q/dt3|) on each side, at most 1e-6 * 1e2 ~ 1e-4 on the chin-up plans (|d3q/dt3|
/// below ~1e2 rad/s^3), plus rounding 4 eps |q| / h ~ 1e-8; a velocity that misses the
/// optimum by 1e-3 rad/s already makes qdd jump by ~1e-2 rad/s^2.
inline constexpr double kKnotJump = 1e-3;

/// Quadrature of a cubic-squared integrand by 8-point Gauss-Legendre per panel
/// is exact up to rounding; allows for summation over ~100 panels.
inline constexpr double kQuadrature = 1e-11;

/// Trapezoid rule on |P(t)| with kinks: error O(h^2 max|P''|) ~ 1e-6 for the
/// 20001-sample grids used in the energy tests.
inline constexpr double kTrapezoid = 1e-5;

/// Net joint work against Delta U along a 1000-interval chin-up plan: the
/// trapezoid rule on a smooth power of O(1e3) W, error h^2/12 T max|P''| ~ 1e-3 J,
/// relative to E_abs (~1e3 J).
inline constexpr double kWorkEnergy = 1e-4;

/// Generated code against MuJoCo through the shared urdf-oracle: the target of
/// the acceptance test; the oracle prints 17 digits and its own RNEA/CRBA
/// round differently (its README: within 1.2e-13 of an independent reference).
inline constexpr double kOracle = 1e-9;
// constrained dynamics and simulation (constrained_test, simulate_test)

/// The orthogonal-complement and augmented solutions of the same system: both
/// are backward stable, so they differ by cond([M B^T; B 0]) eps ~ 1e3 * 1e-16
/// relative; the issue asks for 1e-9, which leaves a wide margin.
inline constexpr double kMethodAgreement = 1e-9;

/// M qdd + V + G - tau - B^T lambda at a sample: one solve of an n + m system
/// of O(100) N entries; rounding ~1e-13 relative, 1e-9 is the bar.
inline constexpr double kEquationsOfMotion = 1e-9;

/// |Phi| and |B qd + Phi_t| along a run (m, m/s): the bound. The
/// integrator's local error (1e-10 per step) is pulled back by Baumgarte's
/// terms and the projection after every output step; seen 3e-15 on the report's chain.
inline constexpr double kConstraintResidual = 1e-8;

/// qdd and lambda of one constrained system solved twice, once from the emitted
/// M, V, G and constraint terms and once from the numeric ones (rnea.hpp,
/// constraint_set.hpp): the inputs agree to ~1e-15 relative and the solve
/// amplifies that by cond([M B^T; B 0]), ~1e3 on the report's chain near its
/// initial pose, so ~1e-12; 1e-10 leaves a margin, a wrong term would be O(1).
inline constexpr double kEmittedVsNumericSolve = 1e-10;

/// Relative drift of T + U of a free tree with tau = 0 (RKF78 at 1e-12 per step),
/// relative to the largest kinetic energy of the run (U's zero is arbitrary):
/// the bound; seen 3e-14 over 10 s of the chin-up tree.
inline constexpr double kEnergyDrift = 1e-8;

/// E(t) - E(0) against the trapezoid integral of the power on the output grid
/// (h = 1 or 2 ms), relative to the work: the rule's error h^2/12 T max|P''|,
/// |P''| up to ~1e5 W/s^2 on the report's chain, is ~1e-3 J against ~45 J of
/// work (seen 2.6e-3 J, 6e-5 relative); a missing term would be O(1) relative.
inline constexpr double kWorkTrapezoid = 1e-3;

// direct collocation (collocation_test)

/// max |g| of a collocation solution, dynamics (N m) and defects (rad, rad/s): the
/// issue's bound. Ipopt stops on constr_viol_tol = 1e-9 (CollocationOptions' default),
/// and its last Newton step usually takes the violation to rounding (seen ~1e-15).
inline constexpr double kCollocationConstraint = 1e-8;

/// A collocation result, extrapolated (Richardson, N and 2N), against a closed-form
/// optimum: the bound. The extrapolated error is O(h^4), ~1e-8 at N = 40 on
/// the test's O(1) problem; Ipopt is run to tol 1e-12.
inline constexpr double kCollocationKnownOptimum = 1e-6;

/// The numeric RNEA (rnea.hpp) at a collocation solution's nodes against its tau (N m):
/// the bound. Generated and numeric dynamics agree to ~1e-13 and the solution
/// meets its own dynamics to kCollocationConstraint.
inline constexpr double kCollocationRnea = 1e-6;

/// Step of the central differences of the planner's Lagrangian gradient
/// sigma grad f + J^T lambda (exact) that check its exact Hessian, scaled by 1 + |x_k|:
/// near cbrt(eps) ~ 6e-6, where truncation h^2/6 |d3(grad L)| and round-off
/// eps |grad L| / h balance, as for kJacobianFdStep.
inline constexpr double kHessianFdStep = 1e-5;

/// Those differences against the exact Hessian, relative to 1 + |difference|: the
/// issue's bound. Truncation ~2e-11 |d3(grad L)| plus round-off ~2e-11 |grad L|, with
/// O(1) multipliers, states and gradients on the tests' arms, while a missing or
/// misplaced second-derivative term is O(1) relative.
inline constexpr double kHessianFd = 1e-6;

/// The two triangles of autodiff_inverse_dynamics_hessian's (q, q), (qd, qd) and
/// (q, qd) blocks, computed as different entries of the forward-mode sweep, relative to
/// max |H|: only rounding separates them (a few hundred products per entry on arm3d,
/// ~1e-14); a wrong or missing chain-rule term is O(1).
inline constexpr double kHessianSymmetry = 1e-12;

/// Plans (q, tau) of one problem solved with the exact and with the limited-memory
/// Hessian, relative to 1 + max |value|. Both stop at Ipopt's tol = 1e-8 (scaled KKT
/// error), and near the optimum the cost changes only quadratically with the plan, so the
/// plans agree far less closely than their costs (seen on arm2's passive elbow: q 4.7e-8
/// rad, tau 9e-6 N m); a different local optimum would differ by O(1).
inline constexpr double kCollocationHessiansAgree = 1e-5;

/// The costs of those plans, relative: first-order changes vanish at the optimum (seen
/// 1.3e-13 on arm2's passive elbow).
inline constexpr double kCollocationHessiansCost = 1e-9;

/// The split energy form's cost less its regularization against the absolute work
/// int sum |tau qd| dt recomputed from the plan (energy.hpp), relative: the bound.
/// They differ by the trapezoid of 2 min(p+, p-), Ipopt's complementarity at tol 1e-10 (seen
/// ~1e-16 relative: the pair ends at its bound), while a sign error in a power row is O(1).
inline constexpr double kCollocationSplitWork = 1e-6;

/// The error ratio e_N / e_2N of a second-order method: 4, within 3.5 to 4.5 (order
/// 2 +- 0.2) when N is large enough for the O(h^3) terms to fade (N >= 20 on the tests'
/// O(1) problems; seen 3.7 to 3.9).
inline constexpr double kSecondOrderRatioLow = 3.5;
inline constexpr double kSecondOrderRatioHigh = 4.5;
// emitted derivatives and regressor (generated_derivatives_test, generated_regressor_test)

/// First step of the Ridders-extrapolated central differences (derivative_checks.hpp),
/// scaled by 1 + |x_k|: round-off eps |f| / h stays ~1e-14 relative on the first rounds;
/// the tableau shrinks it 1.4-fold per round (to 5e-4 after ten) and extrapolates the h^2,
/// h^4, ... truncation terms away, keeping per entry the estimate whose neighbours agree
/// best. 0.1 was too large for forward dynamics: near a badly conditioned M, qdd changes
/// over less than 0.1 rad and the tableau agreed on wrong values (1e-2 off on arm3d).
inline constexpr double kRiddersFirstStep = 0.01;

/// The emitted derivatives against those extrapolated differences, relative to the scale
/// of the matrix (derivative_checks.hpp relative_to_scale): the bar of issue 16. The
/// extrapolation's own error: seen at most 3.1e-12 for d tau and 2.8e-10 for d qdd
/// (chinup14_sym, cond(M) ~ 1e5), while a missing chain-rule term is O(1) relative.
inline constexpr double kDerivativeVsCentralDifferences = 1e-6;

/// The emitted partials of tau against AutoDiff through the emitted inverse_dynamics (and
/// d tau / d qdd against mass_matrix), relative to the matrix scale: two exact derivatives
/// rounded along different expression trees, a few ulp of the largest products summed
/// (seen at most 9.1e-16); the bar of issue 16.
inline constexpr double kDerivativeVsAutoDiff = 1e-12;

/// The emitted partials of qdd = M^-1 (tau - V - G) against AutoDiff through the emitted
/// forward_dynamics, compared normwise through M: max |M (X - X_ad)| / (||M||_inf max |X_ad|),
/// the backward-error measure of two solutions of M X = B (the bar of issue 16). Entry by
/// entry in accelerations they differ by up to cond(M) ~ 1e5 (chinup14) times their round-off
/// once the two are computed along different expression trees (the partials by the world
/// recursion, M^-1 from the factor): 2.2e-12 of the scale seen (chinup14_sym), while the
/// normwise difference stays below 3e-16 on every tested model.
inline constexpr double kForwardDerivativeVsAutoDiff = 1e-12;

/// forward_dynamics_derivatives of the symbolic-parameter header at its defaults against the
/// numeric header of the same model, relative to the matrix scale: the numeric header folds
/// the parameters into constants, and those ulp-level differences in M and tau reach qdd
/// times cond(M) (chinup14 ~ 1e5), so ~eps cond(M) = 2e-11; seen 1.9e-11.
inline constexpr double kSymbolicVsNumericForwardDerivatives = 1e-10;

/// max |dqdd_dtau M - I|: a backward-stable L^T D L inverse leaves ~n eps cond(M); seen
/// 4.0e-11 on the 24-dof chain and 2.7e-11 on chinup14 (cond(M) ~ 1e5 at random states).
inline constexpr double kMassInverse = 1e-9;


/// Y pi against the emitted inverse_dynamics, and Y_b dpi_b against tau(p') - tau(p), relative
/// to |tau|_inf: two exact expressions of tau rounded along different trees (seen at most
/// 7.3e-16); the bar of issue 16.
inline constexpr double kRegressor = 1e-12;

}  // namespace mbgen::tol
