// The stress sculpture (stress_sculpt, bench_physics, bench_views, bench_interchange): towers of
// 10 rings (400 mm, 5 mm profile) on a 600 mm grid; in each tower the top ring hangs from three
// hooks and every ring below hangs from the one above by vertical strings (pattern "basic"), the
// strings spread evenly so that the total is exactly `strings`. onePiece joins the towers' bottom
// rings in a row by 4 strings each, so that the physics sees one group of bodies.
#pragma once

#include "Builders.h"

#include <QColor>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace testbuild {

inline constexpr int kStressRingsPerTower = 10;

inline model::DocumentData stressSculpture(int hoops, int strings, bool onePiece) {
    constexpr int kRingsPerTower = kStressRingsPerTower;
    model::DocumentData data;
    quint64 next = 1;
    const int towers = std::max(1, hoops / kRingsPerTower);
    const int grid = int(std::ceil(std::sqrt(double(towers))));
    const int links = towers * (kRingsPerTower - 1);
    std::vector<model::HoopId> ring;
    for (int t = 0; t < towers; ++t) {
        const double x = 600.0 * (t % grid), y = 600.0 * (t / grid);
        model::HoopId above;
        for (int i = 0; i < kRingsPerTower; ++i) {
            model::Hoop h = testbuild::circle(400, model::Vec3(x, y, 1500.0 - 80.0 * i));
            h.id = model::HoopId(next++);
            h.name = QStringLiteral("Tower %1 ring %2").arg(t + 1).arg(i + 1);
            h.shape.profile.width = h.shape.profile.height = 5;
            h.shape.profile.segments = 8;
            h.colour = QColor::fromHsv((t * 37 + i * 11) % 360, 120, 200);
            h.densityGPerCm3 = 1.2;
            data.hoops.push_back(h);
            if (i == 0) {
                for (int k = 0; k < 3; ++k) {
                    const double a = 2.0 * std::numbers::pi * k / 3.0;
                    const model::Vec3 local(200.0 * std::cos(a), 200.0 * std::sin(a), 0);
                    data.hooks.push_back(testbuild::data::hook(
                        next++, {}, h.id, h.pose.position + local + model::Vec3(0, 0, 300), local,
                        300));
                }
            } else {
                // Spread `strings` over the links: the first (strings % links) get one more.
                const int link = t * (kRingsPerTower - 1) + (i - 1);
                const int holes = strings / links + (link < strings % links ? 1 : 0);
                model::Sector lower = testbuild::data::sector(next++, {}, above, holes, 0.0, 1.0);
                lower.sideDeg = 180; // under the ring above
                const model::Sector upper =
                    testbuild::data::sector(next++, {}, h.id, holes, 0.0, 1.0);
                data.sectors.push_back(lower);
                data.sectors.push_back(upper);
                data.stringings.push_back(
                    testbuild::data::stringing(next++, {}, lower.id, upper.id, "basic"));
            }
            above = h.id;
        }
        ring.push_back(above); // the bottom ring of the tower
    }
    if (onePiece) {
        // Join each tower's bottom ring to the next tower's by 4 strings: one piece for the physics
        // (one group of 6·hoops unknowns instead of many small ones).
        for (int t = 0; t + 1 < towers; ++t) {
            const model::Sector a =
                testbuild::data::sector(next++, {}, ring[size_t(t)], 4, 0.0, 1.0);
            const model::Sector b =
                testbuild::data::sector(next++, {}, ring[size_t(t + 1)], 4, 0.0, 1.0);
            data.sectors.push_back(a);
            data.sectors.push_back(b);
            data.stringings.push_back(testbuild::data::stringing(next++, {}, a.id, b.id));
        }
    }
    data.nextId = next;
    return data;
}

} // namespace testbuild
