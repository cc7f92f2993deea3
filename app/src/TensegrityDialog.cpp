// TensegrityDialog: see TensegrityDialog.h.
#include "TensegrityDialog.h"

#include <QApplication>
#include <QButtonGroup>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace app {

namespace {
QDoubleSpinBox* field(QWidget* parent, double low, double high, int decimals, const QString& suffix,
                      const QString& tip) {
    auto* box = new QDoubleSpinBox(parent);
    box->setRange(low, high);
    box->setDecimals(decimals);
    box->setSuffix(suffix);
    box->setToolTip(tip);
    box->setFocusPolicy(Qt::StrongFocus);
    return box;
}
} // namespace

TensegrityDialog::TensegrityDialog(QWidget* parent) : QDialog(parent) {
    setObjectName(QStringLiteral("TensegrityDialog"));
    setWindowTitle(tr("New Tensegrity Prism"));
    auto* column = new QVBoxLayout(this);
    auto* intro = new QLabel(
        tr("A Kenner/Snelson prism: struts that touch only strings, held by the strings' "
           "prestress. It is form-found, so that the prestress balances for the real hole "
           "positions on the struts."),
        this);
    intro->setWordWrap(true);
    column->addWidget(intro);
    auto* form = new QFormLayout;
    struts_ = new QSpinBox(this);
    struts_->setRange(3, 12);
    struts_->setToolTip(tr("Number of struts; the strings form two n-gons and n side strings"));
    radius_ =
        field(this, 10, 5000, 1, tr(" mm"), tr("Radius of the circles the strut ends lie on"));
    height_ = field(this, 10, 10000, 1, tr(" mm"),
                    tr("Height between the two circles before form-finding"));
    diameter_ =
        field(this, 0.1, 200, 1, tr(" mm"), tr("Strut diameter: the holes sit on its surface"));
    pretension_ = field(this, 0.1, 1000, 1, tr(" N"),
                        tr("Prestress: the geometric mean of the string tensions"));
    form->addRow(tr("Struts"), struts_);
    form->addRow(tr("Radius"), radius_);
    form->addRow(tr("Height"), height_);
    form->addRow(tr("Strut diameter"), diameter_);
    form->addRow(tr("Pretension"), pretension_);
    standing_ = new QRadioButton(tr("Standing on the ground"), this);
    hanging_ = new QRadioButton(tr("Hanging from hooks"), this);
    auto* group = new QButtonGroup(this);
    group->addButton(standing_);
    group->addButton(hanging_);
    auto* support = new QHBoxLayout;
    support->addWidget(standing_);
    support->addWidget(hanging_);
    form->addRow(tr("Support"), support);
    column->addLayout(form);
    hint_ = new QLabel(this);
    hint_->setWordWrap(true);
    column->addWidget(hint_);
    error_ = new QLabel(this);
    error_->setObjectName(QStringLiteral("TensegrityDialogError"));
    error_->setWordWrap(true);
    error_->setStyleSheet(QStringLiteral("color: #b00020"));
    error_->hide();
    column->addWidget(error_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Create"));
    connect(buttons, &QDialogButtonBox::accepted, this, &TensegrityDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    column->addWidget(buttons);
    connect(struts_, &QSpinBox::valueChanged, this, &TensegrityDialog::updateHint);
    setOptions(physics::PrismOptions{});
}

physics::PrismOptions TensegrityDialog::options() const {
    physics::PrismOptions o;
    o.struts = struts_->value();
    o.radiusMm = radius_->value();
    o.heightMm = height_->value();
    o.strutDiameterMm = diameter_->value();
    o.pretensionN = pretension_->value();
    o.standing = standing_->isChecked();
    return o;
}

void TensegrityDialog::setOptions(const physics::PrismOptions& o) {
    struts_->setValue(o.struts);
    radius_->setValue(o.radiusMm);
    height_->setValue(o.heightMm);
    diameter_->setValue(o.strutDiameterMm);
    pretension_->setValue(o.pretensionN);
    standing_->setChecked(o.standing);
    hanging_->setChecked(!o.standing);
    updateHint();
}

void TensegrityDialog::updateHint() {
    hint_->setText(tr("With thin struts the prism balances at a twist of %1° (90° + 180°/%2).")
                       .arg(physics::selfStressedTwistDeg(struts_->value()), 0, 'f', 1)
                       .arg(struts_->value()));
}

void TensegrityDialog::accept() {
    const physics::PrismOptions o = options();
    const QString problem = physics::checkPrismOptions(o);
    if (!problem.isEmpty()) {
        error_->setText(problem);
        error_->show();
        return;
    }
    QApplication::setOverrideCursor(Qt::WaitCursor);
    result_ = physics::makeTensegrityPrism(o);
    QApplication::restoreOverrideCursor();
    if (!result_.ok) {
        error_->setText(result_.message);
        error_->show();
        return;
    }
    QDialog::accept();
}

} // namespace app
