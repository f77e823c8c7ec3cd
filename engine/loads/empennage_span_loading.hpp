#pragma once
// Slender-body span loadings c c_l of one fin panel in the fin frame F (report fig 10): y is the
// distance from the store axis along the panel, a the body radius, s the semispan, all in
// metres, with 0 <= a < s and a <= y <= s. These are the reverse-flow influence functions of
// report App. I, computed once per empennage; they are not in the per-evaluation path.
//
// Checked against an independent solution (conformal map of the cross section onto a slit and
// the slit's Green's function) in tests/loads/empennage_span_loading_test.cpp.
//
// Thread safety: pure functions.

namespace storesep::loads {

/// (c c_l)_s of report eq I-14, per radian: the fin pair and the body together at unit angle of
/// attack, 4 sqrt((s^2 - y^2)(s^2 y^2 - a^4)) / (s y) [m].
double SlenderLiftSpanLoading(double y_m, double body_radius_m, double semispan_m);

/// Rolling loading of a planar fin pair on the body, report eq I-29 (ref. 16 eq 3-37) [m^2]:
/// the panel loading when the local angle is alpha_r = y_f (a roll rate p = V about x_f, eq I-24).
/// The printed appendix calls it (c c_l)_s, the name of eq I-14; it is (c c_l)_5 of eq I-25
/// (the integrand of eq I-23 is P_5). Tends to 2 y sqrt(s^2 - y^2) as a -> 0.
double PlanarRollSpanLoading(double y_m, double body_radius_m, double semispan_m);

/// Rolling loading (c c_l)_e of a cruciform on the body, report eq I-38 with I-39..I-49
/// (Adams and Dugan, NACA Rept. 1088 eq 18) [m^2], same normalisation as
/// PlanarRollSpanLoading. The junction value (y = a) is the limit of eq I-50, I-51, and the
/// elliptic integrals are formed from k1' = cos 2 gamma so that a vanishing body
/// (k1 = sin 2 gamma -> 1) keeps full accuracy; for a = 0 it is (4 y^2 / pi) artanh sqrt(1 - y^4/s^4).
double CruciformRollSpanLoading(double y_m, double body_radius_m, double semispan_m);

}  // namespace storesep::loads
