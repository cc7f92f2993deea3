// physics/TensegrityTemplate.h — File → New from Template → Tensegrity prism and
// `stringsculpt-cli tensegrity`: the Kenner/Snelson prism of n struts (line-segment hoops, one hole
// at each end) and 3n strings (bottom polygon, top polygon, one side string per strut), generated
// through the form-finding so that it is self-stressed for its real hole positions, standing on the
// ground or hanging from one hook per top node.
#pragma once

#include "physics/FormFinding.h"

#include <model/Types.h>

#include <QString>

namespace physics {

struct PrismOptions {
    int struts = 3;          ///< 3 … 12
    double radiusMm = 150.0; ///< of the node circles
    double heightMm = 260.0; ///< between the node circles (before form-finding)
    double strutDiameterMm = 12.0;
    double pretensionN = 10.0; ///< prestress scale: geometric mean of the string tensions
    bool standing = true;      ///< false: hangs from hooks above the top nodes
    /// Twist (degrees) of the top polygon against the bottom one before form-finding; 0: the
    /// self-stressed twist of thin struts, 90 + 180/n.
    double twistDeg = 0.0;
    bool formFind = true;        ///< false: leave it at twistDeg (for teaching: off its form)
    double holeOffsetMm = 0.005; ///< of the holes from the strut ends, along the strut
    double stringEaN = 2000.0;
    double stringDiameterMm = 1.0;
    double breakingLoadN = 200.0;
    double strutDensityGPerCm3 = 0.6; ///< wood
    double hookLengthMm = 200.0;
};

/// Empty when the options can make a prism; otherwise what is wrong, in one sentence.
QString checkPrismOptions(const PrismOptions& options);
/// 90 + 180/n degrees.
double selfStressedTwistDeg(int struts);

struct PrismResult {
    bool ok = false;
    QString message;
    model::DocumentData data;
    DocumentFormFind form; ///< what the form-finding did (when asked)
};

PrismResult makeTensegrityPrism(const PrismOptions& options);

} // namespace physics
