// The finish library (see Finishes.h). Values are for VTK's physically based shading (metallic /
// roughness workflow); base colours are sRGB.
#include "model/Finishes.h"

#include <QObject>

namespace model {

const std::vector<Finish>& finishes() {
    static const std::vector<Finish> library = [] {
        std::vector<Finish> list;
        auto add = [&list](const char* id, const QString& name, const QString& description,
                           QColor colour, double metallic, double roughness, double opacity,
                           bool tinted, bool hoops, bool strings) {
            Finish f;
            f.id = QString::fromLatin1(id);
            f.displayName = name;
            f.description = description;
            f.baseColour = colour;
            f.metallic = metallic;
            f.roughness = roughness;
            f.opacity = opacity;
            f.tinted = tinted;
            f.forHoops = hoops;
            f.forStrings = strings;
            list.push_back(f);
        };
        add("brass", QObject::tr("Brass"),
            QObject::tr("Polished yellow metal: warm reflections of the surroundings"),
            QColor(0xe1, 0xb8, 0x5c), 1.0, 0.28, 1.0, false, true, true);
        add("steel", QObject::tr("Steel"),
            QObject::tr("Brushed grey metal: cool, slightly blurred reflections"),
            QColor(0xb4, 0xb8, 0xbd), 1.0, 0.38, 1.0, false, true, true);
        add("painted_wood", QObject::tr("Painted wood"),
            QObject::tr("Matte paint on wood, in the hoop's own colour"), QColor(0xc0, 0x8a, 0x4b),
            0.0, 0.75, 1.0, true, true, false);
        add("acrylic", QObject::tr("Acrylic"),
            QObject::tr("Glossy see-through plastic, tinted with the hoop's own colour"),
            QColor(0xd8, 0xe8, 0xf0), 0.0, 0.08, 0.6, true, true, false);
        add("nylon", QObject::tr("Nylon thread"),
            QObject::tr("Smooth monofilament with a soft sheen, in the strings' own colour"),
            QColor(0xf0, 0xf0, 0xf0), 0.0, 0.3, 1.0, true, false, true);
        add("cotton", QObject::tr("Cotton thread"),
            QObject::tr("Matte twisted fibre without highlights, in the strings' own colour"),
            QColor(0xf4, 0xee, 0xe0), 0.0, 0.95, 1.0, true, false, true);
        return list;
    }();
    return library;
}

const Finish* findFinish(const QString& id) {
    for (const Finish& f : finishes())
        if (f.id == id)
            return &f;
    return nullptr;
}

QStringList finishIds(FinishTarget target) {
    QStringList ids;
    for (const Finish& f : finishes())
        if (f.suits(target))
            ids << f.id;
    return ids;
}

QString finishProblem(const QString& id, FinishTarget target) {
    if (id.isEmpty())
        return {};
    const Finish* f = findFinish(id);
    const QStringList suitable = finishIds(target);
    if (!f)
        return QStringLiteral("unknown finish \"%1\" (known: %2; or leave it out for the plain "
                              "colour)")
            .arg(id, suitable.join(", "));
    if (!f->suits(target))
        return QStringLiteral("\"%1\" is not a finish for %2 (use one of: %3)")
            .arg(id, target == FinishTarget::Hoop ? "hoops" : "strings", suitable.join(", "));
    return {};
}

} // namespace model
