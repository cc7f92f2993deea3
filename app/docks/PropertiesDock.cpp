// The properties panel (see PropertiesDock.h).
#include "PropertiesDock.h"

#include "Edits.h"
#include "WheelGuard.h"
#include "model/Document.h"
#include "model/Euler.h"
#include "model/Finishes.h"
#include "model/Patterns.h"
#include "model/commands/FinishCommands.h"
#include "model/commands/HookCommands.h"
#include "model/commands/HoopCommands.h"
#include "model/commands/SceneCommands.h"
#include "model/commands/SectorCommands.h"
#include "model/commands/StringingCommands.h"

#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QPushButton>
#include <QRadialGradient>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTimer>
#include <QToolButton>
#include <QToolTip>
#include <QUndoCommand>
#include <QVBoxLayout>

#include <cmath>

namespace app {

namespace {

void setButtonColour(QPushButton* button, const QColor& colour) {
    button->setText(colour.name());
    button->setStyleSheet(QStringLiteral("QPushButton { background: %1; color: %2; }")
                              .arg(colour.name(), colour.lightness() > 128
                                                      ? QStringLiteral("black")
                                                      : QStringLiteral("white")));
}

const std::pair<sweep::CurveSpec::Kind, const char*> kCurveKinds[] = {
    {sweep::CurveSpec::Kind::Circle, "Circle"},
    {sweep::CurveSpec::Kind::Ellipse, "Ellipse"},
    {sweep::CurveSpec::Kind::Rectangle, "Rectangle"},
    {sweep::CurveSpec::Kind::Triangle, "Triangle"},
    {sweep::CurveSpec::Kind::RegularPolygon, "Regular polygon"},
    {sweep::CurveSpec::Kind::Superellipse, "Superellipse"},
    {sweep::CurveSpec::Kind::LineSegment, "Line segment"},
    {sweep::CurveSpec::Kind::Polyline, "Polyline"},
    {sweep::CurveSpec::Kind::CatmullRom, "Catmull-Rom spline"},
    {sweep::CurveSpec::Kind::BSpline, "B-spline"},
    {sweep::CurveSpec::Kind::Freehand, "Freehand stroke"},
};

const std::pair<sweep::ProfileSpec::Kind, const char*> kProfileKinds[] = {
    {sweep::ProfileSpec::Kind::Circle, "Circle"},
    {sweep::ProfileSpec::Kind::Ellipse, "Ellipse"},
    {sweep::ProfileSpec::Kind::Rectangle, "Rectangle"},
    {sweep::ProfileSpec::Kind::Triangle, "Triangle"},
    {sweep::ProfileSpec::Kind::Polyline, "Polyline"},
};

/// A round swatch of a finish on an object of colour `own` (nullptr: the plain colour): a small
/// lit ball — metals dark at the rim with a sharp highlight, matte finishes evenly lit, acrylic
/// see-through on a checker.
QIcon finishSwatch(const model::Finish* finish, const QColor& own) {
    constexpr int side = 18;
    QPixmap pixmap(side, side);
    pixmap.fill(Qt::transparent);
    QPainter painter(&pixmap);
    painter.setRenderHint(QPainter::Antialiasing);
    const QRectF ball(1.5, 1.5, side - 3, side - 3);
    const QColor base = finish ? finish->colourFor(own) : own;
    if (finish && finish->opacity < 1.0) { // a checker behind see-through finishes
        painter.setPen(Qt::NoPen);
        for (int y = 0; y < side; y += 6)
            for (int x = 0; x < side; x += 6)
                painter.fillRect(x, y, 6, 6, ((x + y) / 6) % 2 ? QColor(90, 90, 90) : Qt::white);
    }
    QRadialGradient light(ball.center() - QPointF(3, 3), side * 0.7);
    const double gloss = finish ? 1.0 - finish->roughness : 0.3;
    const double metal = finish ? finish->metallic : 0.0;
    QColor highlight = base.lighter(int(100 + 80 * gloss));
    if (finish && gloss > 0.5)
        highlight = metal > 0.5 ? base.lighter(190) : QColor(Qt::white);
    QColor rim = base.darker(int(120 + 130 * metal));
    const double alpha = finish ? finish->opacity : 1.0;
    for (QColor* c : {&highlight, &rim})
        c->setAlphaF(float(alpha));
    QColor middle = base;
    middle.setAlphaF(float(alpha));
    light.setColorAt(0.0, highlight);
    light.setColorAt(0.15 + 0.35 * (1.0 - gloss), middle);
    light.setColorAt(1.0, rim);
    painter.setPen(QPen(QColor(0, 0, 0, 90), 0.8));
    painter.setBrush(light);
    painter.drawEllipse(ball);
    return QIcon(pixmap);
}

/// The hoop with that id as the fields read it (an empty hoop once it is gone: the selection
/// prunes itself and the panel rebuilds).
auto hoopGetter(const model::Document& document, model::HoopId id) {
    return [&document, id]() -> const model::Hoop& {
        static const model::Hoop none;
        const model::Hoop* h = document.hoop(id);
        return h ? *h : none;
    };
}

} // namespace

PropertiesDock::PropertiesDock(model::Document& document, views::SelectionModel& selection,
                               QWidget* parent)
    : QDockWidget(tr("Properties"), parent), document_(document), selection_(selection) {
    setObjectName(QStringLiteral("PropertiesDock"));
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    setWidget(scroll);
    WheelGuard::install(scroll);
    connect(&selection_, &views::SelectionModel::changed, this, &PropertiesDock::rebuild);
    using model::Document;
    for (auto signal : {&Document::hoopPoseChanged, &Document::hoopGeometryChanged,
                        &Document::hoopAppearanceChanged, &Document::hoopMaterialChanged})
        connect(&document_, signal, this, &PropertiesDock::refresh);
    connect(&document_, &Document::sectorChanged, this, &PropertiesDock::refresh);
    connect(&document_, &Document::stringingChanged, this, &PropertiesDock::refresh);
    connect(&document_, &Document::hookChanged, this, &PropertiesDock::refresh);
    connect(&document_, &Document::sceneChanged, this, &PropertiesDock::refresh);
    connect(&document_, &Document::documentReset, this, &PropertiesDock::rebuild);
    // A hoop that became a mesh part, or stopped being one (undo), needs other fields.
    connect(&document_, &Document::hoopGeometryChanged, this, [this](model::HoopId id) {
        const model::Hoop* h = document_.hoop(id);
        if (shown_ && shown_->kind == views::SelectionItem::Kind::Hoop && shown_->id == id.value &&
            h && h->shape.isMesh() != shownHoopIsMesh_)
            QMetaObject::invokeMethod(this, &PropertiesDock::rebuild, Qt::QueuedConnection);
    });
    rebuild();
}

QWidget* PropertiesDock::field(const QString& label) const {
    return fields_.value(label);
}

void PropertiesDock::addRow(const QString& label, QWidget* field, std::function<void()> refresher) {
    form_->addRow(label + QLatin1Char(':'), field);
    fields_.insert(label, field);
    if (refresher) {
        refresher();
        refreshers_.push_back(std::move(refresher));
    }
}

QDoubleSpinBox* PropertiesDock::number(const QString& label, double min, double max, int decimals,
                                       const QString& suffix, std::function<double()> get,
                                       std::function<void(double)> set, const QString& tip) {
    auto* box = new QDoubleSpinBox(page_);
    box->setRange(min, max);
    box->setDecimals(decimals);
    box->setSuffix(suffix);
    box->setKeyboardTracking(false);
    box->setAccelerated(true);
    box->setToolTip(tip);
    connect(box, &QDoubleSpinBox::valueChanged, this, [this, box, label, get, set](double value) {
        if (std::abs(value - get()) <= 1e-12)
            return;
        // History names the edit: "Set X of 'Ring 2' to −20.0 mm".
        QString shown = box->textFromValue(value) + box->suffix();
        shown.replace(QLatin1Char('-'), QChar(0x2212));
        editText_ = tr("Set %1 of %2 to %3").arg(label, shownName(), shown.trimmed());
        set(value);
        editText_.clear();
    });
    addRow(label, box, [box, get] {
        if (box->hasFocus())
            return;
        const QSignalBlocker block(box);
        box->setValue(get());
    });
    return box;
}

void PropertiesDock::rebuild() {
    refreshers_.clear();
    fields_.clear();
    page_ = new QWidget;
    column_ = new QVBoxLayout(page_);
    column_->setContentsMargins(4, 4, 4, 4);
    column_->setSpacing(2);
    auto* head = new QWidget(page_);
    form_ = new QFormLayout(head);
    form_->setContentsMargins(0, 0, 0, 0);
    form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    column_->addWidget(head);
    const QList<views::SelectionItem>& items = selection_.items();
    shown_.reset();
    if (!items.isEmpty())
        shown_ = items.front();
    if (!shown_) {
        buildScene();
    } else {
        switch (shown_->kind) {
        case views::SelectionItem::Kind::Hoop:
            buildHoop(model::HoopId(shown_->id));
            break;
        case views::SelectionItem::Kind::Sector:
            buildSector(model::SectorId(shown_->id));
            break;
        case views::SelectionItem::Kind::Stringing:
            buildStringing(model::StringingId(shown_->id));
            break;
        case views::SelectionItem::Kind::Hook:
            buildHook(model::HookId(shown_->id));
            break;
        }
    }
    if (items.size() > 1)
        form_->addRow(
            new QLabel(tr("<i>%1 objects selected; showing the first.</i>").arg(items.size())));
    column_->addStretch(1);
    static_cast<QScrollArea*>(widget())->setWidget(page_);
}

void PropertiesDock::push(QUndoCommand* command) {
    if (!editText_.isEmpty())
        command->setText(editText_);
    document_.undoStack().push(command);
}

QString PropertiesDock::shownName() const {
    if (!shown_)
        return tr("the scene");
    QString name;
    switch (shown_->kind) {
    case views::SelectionItem::Kind::Hoop:
        if (const model::Hoop* h = document_.hoop(model::HoopId(shown_->id)))
            name = h->name;
        break;
    case views::SelectionItem::Kind::Sector:
        if (const model::Sector* s = document_.sector(model::SectorId(shown_->id)))
            name = s->name;
        break;
    case views::SelectionItem::Kind::Stringing:
        if (const model::Stringing* s = document_.stringing(model::StringingId(shown_->id)))
            name = s->name;
        break;
    case views::SelectionItem::Kind::Hook:
        if (const model::Hook* h = document_.hook(model::HookId(shown_->id)))
            name = h->name;
        break;
    }
    return name.isEmpty() ? tr("the selection") : QStringLiteral("'%1'").arg(name);
}

void PropertiesDock::beginSection(const QString& title) {
    auto* header = new QToolButton(page_);
    header->setObjectName(QStringLiteral("Section ") + title);
    header->setText(title);
    header->setCheckable(true);
    header->setChecked(!collapsed_.contains(title));
    header->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    header->setArrowType(header->isChecked() ? Qt::DownArrow : Qt::RightArrow);
    header->setAutoRaise(true);
    header->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    QFont bold = header->font();
    bold.setBold(true);
    header->setFont(bold);
    header->setToolTip(tr("Show or hide these fields"));
    auto* body = new QWidget(page_);
    body->setVisible(header->isChecked());
    form_ = new QFormLayout(body);
    form_->setContentsMargins(12, 0, 0, 4);
    form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    connect(header, &QToolButton::toggled, this, [this, header, body, title](bool open) {
        header->setArrowType(open ? Qt::DownArrow : Qt::RightArrow);
        body->setVisible(open);
        if (open)
            collapsed_.remove(title);
        else
            collapsed_.insert(title);
    });
    column_->addWidget(header);
    column_->addWidget(body);
}

void PropertiesDock::refresh() {
    // The object may be gone (undo of its creation): the selection prunes itself and rebuilds.
    for (const auto& refresher : refreshers_)
        refresher();
}

void PropertiesDock::buildScene() {
    form_->addRow(new QLabel(tr("<b>Scene</b> — select an object to edit it")));
    auto scene = [this] { return document_.scene(); };
    number(
        tr("Ground height"), -100000, 100000, 1, tr(" mm"),
        [scene] { return scene().groundHeightMm; },
        [this, scene](double v) {
            model::Scene s = scene();
            s.groundHeightMm = v;
            push(new model::EditSceneCommand(document_, s));
        });
    number(
        tr("Gravity"), 0, 100000, 1, tr(" mm/s²"), [scene] { return -scene().gravityMmPerS2.z(); },
        [this, scene](double v) {
            model::Scene s = scene();
            s.gravityMmPerS2 = Eigen::Vector3d(0, 0, -v);
            push(new model::EditSceneCommand(document_, s));
        },
        tr("Downwards (−Z); 9810 mm/s² on Earth"));
    number(
        tr("Fabrication tolerance"), 0, 100, 3, tr(" mm"),
        [scene] { return scene().fabricationToleranceMm; },
        [this, scene](double v) {
            model::Scene s = scene();
            s.fabricationToleranceMm = v;
            push(new model::EditSceneCommand(document_, s));
        },
        tr("How far a hole may end up from where it is drawn: a self-stress (tensegrity) is "
           "counted "
           "when the design is within this of one"));
    number(
        tr("Ground friction"), 0, 10, 2, QString(), [scene] { return scene().groundFriction; },
        [this, scene](double v) {
            model::Scene s = scene();
            s.groundFriction = v;
            push(new model::EditSceneCommand(document_, s));
        },
        tr("Coulomb friction coefficient between parts standing on the ground and the ground"));
}

void PropertiesDock::buildHoop(model::HoopId id) {
    // The fields in a few sections, each one step: who it is, where it is, what shape it has.
    shownHoopIsMesh_ = hoopGetter(document_, id)().shape.isMesh();
    buildHoopIdentity(id);
    beginSection(tr("Pose"));
    buildHoopPose(id);
    if (shownHoopIsMesh_) {
        // An imported mesh part: no curve, profile or sweep fields; what the mesh is instead.
        beginSection(tr("Mesh part"));
        buildMeshPart(id);
        return;
    }
    beginSection(tr("Shape"));
    buildHoopShape(id);
    beginSection(tr("Profile and material"));
    buildHoopProfile(id);
}

void PropertiesDock::buildHoopIdentity(model::HoopId id) {
    const auto hoop = hoopGetter(document_, id);
    form_->addRow(new QLabel(shownHoopIsMesh_ ? tr("<b>Mesh part</b>") : tr("<b>Hoop</b>")));
    auto* name = new QLineEdit(page_);
    connect(name, &QLineEdit::editingFinished, this, [this, id, name, hoop] {
        if (name->text() != hoop().name)
            push(new model::RenameCommand(document_, id, name->text()));
    });
    addRow(tr("Name"), name, [name, hoop] {
        if (!name->hasFocus())
            name->setText(hoop().name);
    });
    auto* colour = new QPushButton(page_);
    connect(colour, &QPushButton::clicked, this, [this, id, hoop] {
        const QColor c = QColorDialog::getColor(hoop().colour, this, tr("Hoop Colour"));
        if (c.isValid())
            push(new model::RecolourHoopCommand(document_, id, c));
    });
    addRow(tr("Colour"), colour, [colour, hoop] { setButtonColour(colour, hoop().colour); });
    finishCombo(
        model::FinishTarget::Hoop, [hoop] { return hoop().finish; },
        [hoop] { return hoop().colour; },
        [this, id](const QString& finish) {
            return new model::SetHoopFinishCommand(document_, id, finish);
        });
}

QComboBox* PropertiesDock::finishCombo(model::FinishTarget target, std::function<QString()> finish,
                                       std::function<QColor()> colour,
                                       std::function<QUndoCommand*(const QString&)> command) {
    auto* combo = new QComboBox(page_);
    combo->setObjectName(QStringLiteral("FinishCombo"));
    combo->addItem(tr("Plain colour"), QString());
    combo->setItemData(0, tr("The colour above, shaded as in editing"), Qt::ToolTipRole);
    for (const model::Finish& f : model::finishes()) {
        if (!f.suits(target))
            continue;
        combo->addItem(f.displayName, f.id);
        combo->setItemData(combo->count() - 1, f.description, Qt::ToolTipRole);
    }
    combo->setToolTip(target == model::FinishTarget::Hoop
                          ? tr("The material the hoop is rendered with (physically based "
                               "shading lit by a studio); tinted finishes use the colour above")
                          : tr("The material the strings are rendered with (physically based "
                               "shading lit by a studio); threads use the colour above"));
    connect(combo, &QComboBox::activated, this, [this, combo, finish, command](int index) {
        const QString id = combo->itemData(index).toString();
        if (id == finish())
            return;
        editText_ = tr("Set %1 of %2 to %3").arg(tr("Finish"), shownName(), combo->itemText(index));
        push(command(id));
        editText_.clear();
    });
    addRow(tr("Finish"), combo, [combo, finish, colour] {
        const QSignalBlocker block(combo);
        for (int i = 0; i < combo->count(); ++i)
            combo->setItemIcon(
                i, finishSwatch(model::findFinish(combo->itemData(i).toString()), colour()));
        int index = combo->findData(finish());
        if (index < 0) { // a finish this kind of object does not offer (set elsewhere)
            combo->addItem(finish(), finish());
            index = combo->count() - 1;
        }
        combo->setCurrentIndex(index);
    });
    return combo;
}

void PropertiesDock::buildHoopPose(model::HoopId id) {
    const auto hoop = hoopGetter(document_, id);
    const char* axes[] = {"X", "Y", "Z"};
    for (int axis = 0; axis < 3; ++axis) {
        number(
            QString::fromLatin1(axes[axis]), -100000, 100000, 1, tr(" mm"),
            [hoop, axis] { return hoop().pose.position[axis]; },
            [this, id, hoop, axis](double v) {
                model::Pose pose = hoop().pose;
                pose.position[axis] = v;
                push(new model::MoveHoopCommand(document_, id, pose, 0));
            });
    }
    for (int axis = 0; axis < 3; ++axis) {
        number(
            tr("Rotation %1").arg(QLatin1String(axes[axis])), -360, 360, 2, tr(" °"),
            [hoop, axis] { return model::eulerDegrees(hoop().pose.rotation)[axis]; },
            [this, id, hoop, axis](double v) {
                Eigen::Vector3d e = model::eulerDegrees(hoop().pose.rotation);
                e[axis] = v;
                model::Pose pose = hoop().pose;
                pose.rotation = model::fromEulerDegrees(e);
                push(new model::MoveHoopCommand(document_, id, pose, 0));
            },
            tr("Fixed-axis angles: about X, then Y, then Z"));
    }
}

void PropertiesDock::buildMeshPart(model::HoopId id) {
    const auto hoop = hoopGetter(document_, id);
    number(
        tr("Density"), 0.01, 30, 3, tr(" g/cm³"), [hoop] { return hoop().densityGPerCm3; },
        [this, id](double v) { push(new model::EditHoopMaterialCommand(document_, id, v)); },
        tr("Wood ≈ 0.6, acrylic 1.2, aluminium 2.7, steel 7.85"));
    auto* meshInfo = new QLabel(page_);
    meshInfo->setTextInteractionFlags(Qt::TextSelectableByMouse);
    meshInfo->setWordWrap(true);
    addRow(tr("Mesh part"), meshInfo, [this, id, meshInfo, hoop] {
        const model::Hoop& h = hoop();
        const sweep::HoopSolid& solid = document_.solid(id);
        const sweep::MassProperties mass = solid.massProperties(h.densityGPerCm3 / 1000.0);
        QString text = tr("%1 triangles · %2 vertices\nvolume %3 cm³ · mass %4 g")
                           .arg(solid.mesh().triangleCount())
                           .arg(solid.mesh().vertexCount())
                           .arg(mass.volume / 1000.0, 0, 'f', 2)
                           .arg(mass.mass, 0, 'f', 1);
        if (!h.shape.meshSource.isEmpty())
            text += tr("\nfrom %1 (%2)").arg(h.shape.meshSource, h.shape.meshUnits);
        text += tr("\nimported mesh parts carry no holes");
        const QString error = document_.solidError(id);
        if (!error.isEmpty())
            text += QStringLiteral("\n⚠ ") + error;
        meshInfo->setText(text);
    });
}

void PropertiesDock::buildHoopShape(model::HoopId id) {
    const auto hoop = hoopGetter(document_, id);
    auto* shapeKind = new QComboBox(page_);
    for (const auto& [kind, text] : kCurveKinds)
        shapeKind->addItem(tr(text), int(kind));
    connect(shapeKind, &QComboBox::activated, this, [this, id, hoop, shapeKind](int index) {
        model::HoopShape shape = hoop().shape;
        const auto kind = sweep::CurveSpec::Kind(shapeKind->itemData(index).toInt());
        if (kind == shape.curve.kind)
            return;
        const bool needsPoints = kind == sweep::CurveSpec::Kind::Polyline ||
                                 kind == sweep::CurveSpec::Kind::CatmullRom ||
                                 kind == sweep::CurveSpec::Kind::BSpline ||
                                 kind == sweep::CurveSpec::Kind::Freehand;
        if (needsPoints && shape.curve.points.size() < 3) {
            // Start from the current outline so the hoop keeps its look.
            const auto& line = document_.solid(id).centreline();
            const size_t step = std::max<size_t>(1, line.size() / 16);
            shape.curve.points.clear();
            for (size_t i = 0; i < line.size(); i += step)
                shape.curve.points.push_back(line[i]);
        }
        shape.curve.kind = kind;
        push(new model::EditHoopShapeCommand(document_, id, shape));
    });
    addRow(tr("Shape"), shapeKind, [shapeKind, hoop] {
        const QSignalBlocker block(shapeKind);
        shapeKind->setCurrentIndex(shapeKind->findData(int(hoop().shape.curve.kind)));
    });
    auto shapeNumber = [&](const QString& label, double min, double max,
                           double sweep::CurveSpec::*member, const QString& suffix) {
        number(
            label, min, max, 1, suffix, [hoop, member] { return hoop().shape.curve.*member; },
            [this, id, hoop, member](double v) {
                model::HoopShape shape = hoop().shape;
                shape.curve.*member = v;
                push(new model::EditHoopShapeCommand(document_, id, shape));
            });
    };
    shapeNumber(tr("Width"), 1, 100000, &sweep::CurveSpec::width, tr(" mm"));
    shapeNumber(tr("Height"), 1, 100000, &sweep::CurveSpec::height, tr(" mm"));
    shapeNumber(tr("Corner radius"), 0, 100000, &sweep::CurveSpec::cornerRadius, tr(" mm"));
    shapeNumber(tr("Exponent"), 0.2, 100, &sweep::CurveSpec::exponent, QString());
    auto* sides = new QSpinBox(page_);
    sides->setRange(3, 64);
    sides->setKeyboardTracking(false);
    connect(sides, &QSpinBox::valueChanged, this, [this, id, hoop](int v) {
        if (v == hoop().shape.curve.sides)
            return;
        model::HoopShape shape = hoop().shape;
        shape.curve.sides = v;
        push(new model::EditHoopShapeCommand(document_, id, shape));
    });
    addRow(tr("Sides"), sides, [sides, hoop] {
        const QSignalBlocker block(sides);
        sides->setValue(hoop().shape.curve.sides);
    });
}

void PropertiesDock::buildHoopProfile(model::HoopId id) {
    const auto hoop = hoopGetter(document_, id);
    auto* profileKind = new QComboBox(page_);
    for (const auto& [kind, text] : kProfileKinds)
        profileKind->addItem(tr(text), int(kind));
    connect(profileKind, &QComboBox::activated, this, [this, id, hoop, profileKind](int index) {
        sweep::ProfileSpec profile = hoop().shape.profile;
        profile.kind = sweep::ProfileSpec::Kind(profileKind->itemData(index).toInt());
        if (profile.kind == sweep::ProfileSpec::Kind::Polyline && profile.points.size() < 3)
            profile.points = {{-0.5 * profile.width, -0.5 * profile.height},
                              {0.5 * profile.width, -0.5 * profile.height},
                              {0.0, 0.5 * profile.height}};
        push(new model::EditHoopProfileCommand(document_, id, profile));
    });
    addRow(tr("Profile"), profileKind, [profileKind, hoop] {
        const QSignalBlocker block(profileKind);
        profileKind->setCurrentIndex(profileKind->findData(int(hoop().shape.profile.kind)));
    });
    auto profileNumber = [&](const QString& label, double min, double max,
                             double sweep::ProfileSpec::*member, const QString& suffix,
                             int decimals) {
        number(
            label, min, max, decimals, suffix,
            [hoop, member] { return hoop().shape.profile.*member; },
            [this, id, hoop, member](double v) {
                sweep::ProfileSpec profile = hoop().shape.profile;
                profile.*member = v;
                push(new model::EditHoopProfileCommand(document_, id, profile));
            });
    };
    profileNumber(tr("Profile width"), 0.1, 1000, &sweep::ProfileSpec::width, tr(" mm"), 2);
    profileNumber(tr("Profile height"), 0.1, 1000, &sweep::ProfileSpec::height, tr(" mm"), 2);
    profileNumber(tr("Twist at start"), -3600, 3600, &sweep::ProfileSpec::twistStartDeg, tr(" °"),
                  1);
    profileNumber(tr("Twist at end"), -3600, 3600, &sweep::ProfileSpec::twistEndDeg, tr(" °"), 1);
    profileNumber(tr("Scale at start"), 0.05, 20, &sweep::ProfileSpec::scaleStart, tr(" ×"), 2);
    profileNumber(tr("Scale at end"), 0.05, 20, &sweep::ProfileSpec::scaleEnd, tr(" ×"), 2);
    number(
        tr("Density"), 0.01, 30, 3, tr(" g/cm³"), [hoop] { return hoop().densityGPerCm3; },
        [this, id](double v) { push(new model::EditHoopMaterialCommand(document_, id, v)); },
        tr("Wood ≈ 0.6, acrylic 1.2, aluminium 2.7, steel 7.85"));

    auto* info = new QLabel(page_);
    info->setTextInteractionFlags(Qt::TextSelectableByMouse);
    addRow(tr("Derived"), info, [this, id, info, hoop] {
        const sweep::HoopSolid& solid = document_.solid(id);
        const sweep::MassProperties mass = solid.massProperties(hoop().densityGPerCm3 / 1000.0);
        QString text =
            tr("length %1 mm · mass %2 g").arg(solid.length(), 0, 'f', 1).arg(mass.mass, 0, 'f', 1);
        const QString error = document_.solidError(id);
        if (!error.isEmpty())
            text += QStringLiteral("\n⚠ ") + error;
        info->setText(text);
    });
}

void PropertiesDock::buildSector(model::SectorId id) {
    auto sector = [this, id]() -> const model::Sector& {
        static const model::Sector none;
        const model::Sector* s = document_.sector(id);
        return s ? *s : none;
    };
    auto pushSector = [this](const model::Sector& s) {
        push(new model::EditSectorCommand(document_, s));
    };
    form_->addRow(new QLabel(tr("<b>Sector</b>")));
    auto* name = new QLineEdit(page_);
    connect(name, &QLineEdit::editingFinished, this, [this, id, name, sector] {
        if (name->text() != sector().name)
            push(new model::RenameCommand(document_, id, name->text()));
    });
    addRow(tr("Name"), name, [name, sector] {
        if (!name->hasFocus())
            name->setText(sector().name);
    });
    number(
        tr("Start"), 0, 100, 2, tr(" %"), [sector] { return 100.0 * sector().start; },
        [sector, pushSector](double v) {
            model::Sector s = sector();
            s.start = v / 100.0;
            pushSector(s);
        },
        tr("Where the holes begin, as a share of the hoop's length from its seam"));
    number(
        tr("End"), 0, 100, 2, tr(" %"), [sector] { return 100.0 * sector().end; },
        [sector, pushSector](double v) {
            model::Sector s = sector();
            s.end = v / 100.0;
            pushSector(s);
        },
        tr("Where the holes end; less than the start wraps past the seam; equal = whole loop"));
    auto* holes = new QSpinBox(page_);
    holes->setRange(1, 10000);
    holes->setKeyboardTracking(false);
    connect(holes, &QSpinBox::valueChanged, this, [this, id, holes](int v) {
        QString problem;
        if (edits::setSectorHoles(document_, id, v, &problem) || problem.isEmpty())
            return;
        // Refused (a formula would point past the holes): say why, at the field, and show
        // the document's count again.
        QToolTip::showText(holes->mapToGlobal(QPoint(0, holes->height())),
                           tr("Not changed: %1").arg(problem), holes);
        QTimer::singleShot(0, this, [this] { refresh(); });
    });
    addRow(tr("Holes"), holes, [holes, sector] {
        const QSignalBlocker block(holes);
        holes->setValue(sector().anchorCount);
    });
    number(
        tr("Side"), -360, 360, 1, tr(" °"), [sector] { return sector().sideDeg; },
        [sector, pushSector](double v) {
            model::Sector s = sector();
            s.sideDeg = v;
            pushSector(s);
        },
        tr("Angle around the profile where the holes are drilled"));
    auto* direction = new QComboBox(page_);
    direction->addItem(tr("Forward"), int(model::SectorDirection::Forward));
    direction->addItem(tr("Reverse"), int(model::SectorDirection::Reverse));
    connect(direction, &QComboBox::activated, this, [sector, pushSector, direction](int index) {
        model::Sector s = sector();
        s.direction = model::SectorDirection(direction->itemData(index).toInt());
        if (s.direction != sector().direction)
            pushSector(s);
    });
    addRow(tr("Direction"), direction, [direction, sector] {
        const QSignalBlocker block(direction);
        direction->setCurrentIndex(direction->findData(int(sector().direction)));
    });
}

void PropertiesDock::buildStringing(model::StringingId id) {
    auto stringing = [this, id]() -> const model::Stringing& {
        static const model::Stringing none;
        const model::Stringing* s = document_.stringing(id);
        return s ? *s : none;
    };
    form_->addRow(new QLabel(tr("<b>Stringing</b> — the Pattern panel shows its index pairs")));
    auto* name = new QLineEdit(page_);
    connect(name, &QLineEdit::editingFinished, this, [this, id, name, stringing] {
        if (name->text() != stringing().name)
            push(new model::RenameCommand(document_, id, name->text()));
    });
    addRow(tr("Name"), name, [name, stringing] {
        if (!name->hasFocus())
            name->setText(stringing().name);
    });
    auto* colour = new QPushButton(page_);
    connect(colour, &QPushButton::clicked, this, [this, id, stringing] {
        const QColor c = QColorDialog::getColor(stringing().colour, this, tr("String Colour"));
        edits::recolourStringing(document_, id, c);
    });
    addRow(tr("Colour"), colour,
           [colour, stringing] { setButtonColour(colour, stringing().colour); });
    finishCombo(
        model::FinishTarget::Stringing, [stringing] { return stringing().finish; },
        [stringing] { return stringing().colour; },
        [this, id](const QString& finish) {
            return new model::SetStringingFinishCommand(document_, id, finish);
        });
    auto material = [this, id, stringing](auto edit) {
        model::StringMaterial m = stringing().material;
        edit(m);
        push(new model::EditStringMaterialCommand(document_, id, m));
    };
    number(
        tr("Diameter"), 0.01, 50, 2, tr(" mm"),
        [stringing] { return stringing().material.diameterMm; },
        [material](double v) { material([v](model::StringMaterial& m) { m.diameterMm = v; }); });
    number(
        tr("Stiffness EA"), 1, 1e9, 0, tr(" N"),
        [stringing] { return stringing().material.stiffnessEaN; },
        [material](double v) { material([v](model::StringMaterial& m) { m.stiffnessEaN = v; }); },
        tr("Axial stiffness: Young's modulus times cross-section area"));
    number(
        tr("Breaking load"), 0.1, 1e7, 1, tr(" N"),
        [stringing] { return stringing().material.breakingLoadN; },
        [material](double v) { material([v](model::StringMaterial& m) { m.breakingLoadN = v; }); });
    number(
        tr("Pretension"), 0, 1e6, 2, tr(" N"),
        [stringing] { return stringing().material.pretensionN; },
        [material](double v) { material([v](model::StringMaterial& m) { m.pretensionN = v; }); },
        tr("Tension each string carries at the design (prestress): it is cut shorter by the "
           "stretch, "
           "length / (1 + pretension / EA). Physics → Find Form balances the pretensions of a "
           "tensegrity."));
    auto* info = new QLabel(page_);
    addRow(tr("Strings"), info, [this, id, info] {
        double total = 0;
        for (const model::StringSegment& s : document_.strings(id))
            total += s.length;
        info->setText(tr("%1 strings, %2 mm of thread")
                          .arg(document_.strings(id).size())
                          .arg(total, 0, 'f', 0));
    });
}

void PropertiesDock::buildHook(model::HookId id) {
    auto hook = [this, id]() -> const model::Hook& {
        static const model::Hook none;
        const model::Hook* h = document_.hook(id);
        return h ? *h : none;
    };
    form_->addRow(new QLabel(tr("<b>Hook</b>")));
    const char* axes[] = {"X", "Y", "Z"};
    for (int axis = 0; axis < 3; ++axis) {
        number(
            QString::fromLatin1(axes[axis]), -100000, 100000, 1, tr(" mm"),
            [hook, axis] { return hook().position[axis]; },
            [this, hook, axis](double v) {
                model::Hook h = hook();
                h.position[axis] = v;
                push(new model::EditHookCommand(document_, h));
            });
    }
    auto* kind = new QComboBox(page_);
    kind->addItem(tr("Rope (can swing)"), int(model::HookKind::Rope));
    kind->addItem(tr("Pin (holds the point)"), int(model::HookKind::Pin));
    kind->setToolTip(tr("A rope hangs the hoop from the fixed point; a pin holds the hoop's point "
                        "where it is, in every direction, like a post"));
    connect(kind, &QComboBox::activated, this, [this, hook, kind](int index) {
        model::Hook h = hook();
        h.kind = model::HookKind(kind->itemData(index).toInt());
        if (h.kind != hook().kind)
            push(new model::EditHookCommand(document_, h));
    });
    addRow(tr("Kind"), kind, [kind, hook] {
        const QSignalBlocker block(kind);
        kind->setCurrentIndex(kind->findData(int(hook().kind)));
    });
    number(
        tr("String length"), 1, 100000, 1, tr(" mm"), [hook] { return hook().lengthMm; },
        [this, hook](double v) {
            model::Hook h = hook();
            h.lengthMm = v;
            push(new model::EditHookCommand(document_, h));
        });
    number(
        tr("Pretension"), 0, 1e6, 2, tr(" N"), [hook] { return hook().pretensionN; },
        [this, hook](double v) {
            model::Hook h = hook();
            h.pretensionN = v;
            push(new model::EditHookCommand(document_, h));
        },
        tr("Rope hooks: tension the hook string carries at the design (prestress)"));
}

} // namespace app
