// Body-segment parameters of de Leva (1996), Table 4, embedded in the binary.
#pragma once

#include <string>
#include <vector>

namespace mbgen {

enum class Sex { kMale, kFemale };

/// One row of de Leva (1996) Table 4. Percentages as printed: mass in % of body
/// mass; CoM and radii of gyration in % of the segment length, the CoM measured
/// from `origin` towards `other`.
struct DeLevaRow {
  const char* segment;  ///< "head", "upper_trunk", "thigh", ...
  bool main;            ///< upper half of Table 4 (false: the alternative endpoints)
  const char* origin;   ///< landmark the CoM is measured from (VERT, SUPR, HJC, ...)
  const char* other;    ///< the other endpoint
  Sex sex;
  double length_mm;
  double mass_pct;
  double cm_pct;
  double r_sagittal_pct;      ///< about the antero-posterior axis (mbgen convention)
  double r_transverse_pct;    ///< about the medio-lateral axis
  double r_longitudinal_pct;  ///< about the segment's long axis
};

/// All 42 rows (21 segment definitions x 2 sexes), in the order of
/// data/anthropometry/deleva1996.csv.
const std::vector<DeLevaRow>& deleva1996_table();

/// Mean stature of de Leva's sample, to which the table lengths belong, mm.
double deleva1996_stature_mm(Sex sex);

}  // namespace mbgen
