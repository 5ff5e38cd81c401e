#pragma once
// Segment inertia parameters of young adults, from
//   P. de Leva, "Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters",
//   Journal of Biomechanics 29(9):1223-1230, 1996, Table 4.
// Lengths are the table's mean segment lengths (mm) for its reference subjects; masses are
// fractions of body mass; centre-of-mass positions are fractions of the segment length from
// the proximal (for the trunk and head: the cranial) endpoint; radii of gyration are
// fractions of the segment length about the sagittal (antero-posterior), transverse
// (medio-lateral) and longitudinal axes of the segment in the anatomical position.

namespace ergolift::anthropometry {

enum class Sex { female, male };

struct SegmentRow {
  double length_mm;
  double mass_fraction;
  double com_fraction;  // from the proximal / cranial endpoint
  double r_sagittal;
  double r_transverse;
  double r_longitudinal;
};

struct DeLevaTable {
  double stature_mm;   // reference stature of the table's subjects
  double head_vertex_gonion_mm;  // VERT-MIDG: used for the size of the skull sphere
  SegmentRow head;          // VERT-CERV (vertex to 7th cervical vertebra: head and neck)
  SegmentRow upper_trunk;   // SUPR-XYPH (suprasternale to xiphoid)
  SegmentRow middle_trunk;  // XYPH-OMPH (xiphoid to omphalion)
  SegmentRow lower_trunk;   // OMPH-MIDH (omphalion to the midpoint of the hip joint centres)
  SegmentRow upper_arm;     // shoulder to elbow joint centre
  SegmentRow forearm;       // elbow to wrist joint centre
  SegmentRow hand;          // wrist joint centre to the 3rd metacarpale
  SegmentRow thigh;         // hip to knee joint centre
  SegmentRow shank;         // knee joint centre to the lateral malleolus
  SegmentRow foot;          // heel to the tip of the longest toe
};

inline constexpr DeLevaTable de_leva_female{
    1735.0, 200.2,
    {243.7, 0.0668, 0.4841, 0.271, 0.295, 0.261},
    {142.5, 0.1545, 0.2077, 0.746, 0.502, 0.718},
    {205.3, 0.1465, 0.4512, 0.433, 0.354, 0.415},
    {181.5, 0.1247, 0.4920, 0.433, 0.402, 0.444},
    {275.1, 0.0255, 0.5754, 0.278, 0.260, 0.148},
    {264.3, 0.0138, 0.4559, 0.261, 0.257, 0.094},
    {78.0, 0.0056, 0.7474, 0.531, 0.454, 0.335},
    {368.5, 0.1478, 0.3612, 0.369, 0.364, 0.162},
    {432.3, 0.0481, 0.4416, 0.271, 0.267, 0.093},
    {228.3, 0.0129, 0.4014, 0.299, 0.279, 0.139},
};

inline constexpr DeLevaTable de_leva_male{
    1741.0, 203.3,
    {242.9, 0.0694, 0.5002, 0.303, 0.315, 0.261},
    {170.7, 0.1596, 0.2999, 0.716, 0.454, 0.659},
    {215.5, 0.1633, 0.4502, 0.482, 0.383, 0.468},
    {145.7, 0.1117, 0.6115, 0.615, 0.551, 0.587},
    {281.7, 0.0271, 0.5772, 0.285, 0.269, 0.158},
    {268.9, 0.0162, 0.4574, 0.276, 0.265, 0.121},
    {86.2, 0.0061, 0.7900, 0.628, 0.513, 0.401},
    {422.2, 0.1416, 0.4095, 0.329, 0.329, 0.149},
    {434.0, 0.0433, 0.4459, 0.255, 0.249, 0.103},
    {258.1, 0.0137, 0.4415, 0.257, 0.245, 0.124},
};

constexpr const DeLevaTable& de_leva_table(Sex sex) {
  return sex == Sex::female ? de_leva_female : de_leva_male;
}

}  // namespace ergolift::anthropometry
