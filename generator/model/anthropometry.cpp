// de Leva (1996) Table 4, transcribed from data/anthropometry/deleva1996.csv
// (a test compares the two row by row).
//
// P. de Leva, "Adjustments to Zatsiorsky-Seluyanov's segment inertia
// parameters", Journal of Biomechanics 29(9):1223-1230, 1996, Table 4.
// Sample means: 1741 mm, 73.0 kg (males); 1735 mm, 61.9 kg (females).
#include "anthropometry.hpp"

namespace mbgen {

const std::vector<DeLevaRow>& deleva1996_table() {
  // segment, main, origin, other, sex, length mm, mass %, CoM %, r_sag %, r_trans %, r_long %
  static const std::vector<DeLevaRow> kTable = {
    {"head", true, "VERT", "MIDG", Sex::kMale, 203.3, 6.94, 59.76, 36.2, 37.6, 31.2},
    {"head", true, "VERT", "MIDG", Sex::kFemale, 200.2, 6.68, 58.94, 33.0, 35.9, 31.8},
    {"trunk", true, "SUPR", "MIDH", Sex::kMale, 531.9, 43.46, 44.86, 37.2, 34.7, 19.1},
    {"trunk", true, "SUPR", "MIDH", Sex::kFemale, 529.3, 42.57, 41.51, 35.7, 33.9, 17.1},
    {"upper_trunk", true, "SUPR", "XYPH", Sex::kMale, 170.7, 15.96, 29.99, 71.6, 45.4, 65.9},
    {"upper_trunk", true, "SUPR", "XYPH", Sex::kFemale, 142.5, 15.45, 20.77, 74.6, 50.2, 71.8},
    {"middle_trunk", true, "XYPH", "OMPH", Sex::kMale, 215.5, 16.33, 45.02, 48.2, 38.3, 46.8},
    {"middle_trunk", true, "XYPH", "OMPH", Sex::kFemale, 205.3, 14.65, 45.12, 43.3, 35.4, 41.5},
    {"lower_trunk", true, "OMPH", "MIDH", Sex::kMale, 145.7, 11.17, 61.15, 61.5, 55.1, 58.7},
    {"lower_trunk", true, "OMPH", "MIDH", Sex::kFemale, 181.5, 12.47, 49.20, 43.3, 40.2, 44.4},
    {"upper_arm", true, "SJC", "EJC", Sex::kMale, 281.7, 2.71, 57.72, 28.5, 26.9, 15.8},
    {"upper_arm", true, "SJC", "EJC", Sex::kFemale, 275.1, 2.55, 57.54, 27.8, 26.0, 14.8},
    {"forearm", true, "EJC", "WJC", Sex::kMale, 268.9, 1.62, 45.74, 27.6, 26.5, 12.1},
    {"forearm", true, "EJC", "WJC", Sex::kFemale, 264.3, 1.38, 45.59, 26.1, 25.7, 9.4},
    {"hand", true, "WJC", "MET3", Sex::kMale, 86.2, 0.61, 79.00, 62.8, 51.3, 40.1},
    {"hand", true, "WJC", "MET3", Sex::kFemale, 78.0, 0.56, 74.74, 53.1, 45.4, 33.5},
    {"thigh", true, "HJC", "KJC", Sex::kMale, 422.2, 14.16, 40.95, 32.9, 32.9, 14.9},
    {"thigh", true, "HJC", "KJC", Sex::kFemale, 368.5, 14.78, 36.12, 36.9, 36.4, 16.2},
    {"shank", true, "KJC", "LMAL", Sex::kMale, 434.0, 4.33, 44.59, 25.5, 24.9, 10.3},
    {"shank", true, "KJC", "LMAL", Sex::kFemale, 432.3, 4.81, 44.16, 27.1, 26.7, 9.3},
    {"foot", true, "HEEL", "TTIP", Sex::kMale, 258.1, 1.37, 44.15, 25.7, 24.5, 12.4},
    {"foot", true, "HEEL", "TTIP", Sex::kFemale, 228.3, 1.29, 40.14, 29.9, 27.9, 13.9},
    {"head", false, "VERT", "CERV", Sex::kMale, 242.9, 6.94, 50.02, 30.3, 31.5, 26.1},
    {"head", false, "VERT", "CERV", Sex::kFemale, 243.7, 6.68, 48.41, 27.1, 29.5, 26.1},
    {"trunk", false, "CERV", "MIDH", Sex::kMale, 603.3, 43.46, 51.38, 32.8, 30.6, 16.9},
    {"trunk", false, "CERV", "MIDH", Sex::kFemale, 614.8, 42.57, 49.64, 30.7, 29.2, 14.7},
    {"trunk", false, "MIDS", "MIDH", Sex::kMale, 515.5, 43.46, 43.10, 38.4, 35.8, 19.7},
    {"trunk", false, "MIDS", "MIDH", Sex::kFemale, 497.9, 42.57, 37.82, 37.9, 36.1, 18.2},
    {"upper_trunk", false, "CERV", "XYPH", Sex::kMale, 242.1, 15.96, 50.66, 50.5, 32.0, 46.5},
    {"upper_trunk", false, "CERV", "XYPH", Sex::kFemale, 228.0, 15.45, 50.50, 46.6, 31.4, 44.9},
    {"forearm", false, "EJC", "STYL", Sex::kMale, 266.9, 1.62, 46.08, 27.8, 26.7, 12.2},
    {"forearm", false, "EJC", "STYL", Sex::kFemale, 262.4, 1.38, 45.92, 26.3, 25.9, 9.5},
    {"hand", false, "WJC", "DAC3", Sex::kMale, 187.9, 0.61, 36.24, 28.8, 23.5, 18.4},
    {"hand", false, "WJC", "DAC3", Sex::kFemale, 170.1, 0.56, 34.27, 24.4, 20.8, 15.4},
    {"hand", false, "STYL", "DAC3", Sex::kMale, 189.9, 0.61, 36.91, 28.5, 23.3, 18.2},
    {"hand", false, "STYL", "DAC3", Sex::kFemale, 172.0, 0.56, 35.02, 24.1, 20.6, 15.2},
    {"hand", false, "STYL", "MET3", Sex::kMale, 88.2, 0.61, 79.48, 61.4, 50.2, 39.2},
    {"hand", false, "STYL", "MET3", Sex::kFemale, 79.9, 0.56, 75.34, 51.9, 44.3, 32.7},
    {"shank", false, "KJC", "AJC", Sex::kMale, 440.3, 4.33, 43.95, 25.1, 24.6, 10.2},
    {"shank", false, "KJC", "AJC", Sex::kFemale, 438.6, 4.81, 43.52, 26.7, 26.3, 9.2},
    {"shank", false, "KJC", "SPHY", Sex::kMale, 427.7, 4.33, 45.24, 25.8, 25.3, 10.5},
    {"shank", false, "KJC", "SPHY", Sex::kFemale, 426.0, 4.81, 44.81, 27.5, 27.1, 9.4},
  };
  return kTable;
}

double deleva1996_stature_mm(Sex sex) { return sex == Sex::kMale ? 1741.0 : 1735.0; }

}  // namespace mbgen
