// TensegrityDialog: File → New from Template → Tensegrity Prism… — struts (3–12), radius, height,
// strut diameter and pretension, standing on the ground or hanging from hooks; the prism is made
// by physics::makeTensegrityPrism (form-found, so it is self-stressed for its real holes).
#pragma once

#include "physics/TensegrityTemplate.h"

#include <QDialog>

class QDoubleSpinBox;
class QLabel;
class QRadioButton;
class QSpinBox;

namespace app {

class TensegrityDialog : public QDialog {
    Q_OBJECT
public:
    explicit TensegrityDialog(QWidget* parent = nullptr);

    physics::PrismOptions options() const;
    void setOptions(const physics::PrismOptions& options);
    /// After accept(): the prism made (ok, data, message).
    const physics::PrismResult& result() const { return result_; }

    void accept() override;

private:
    void updateHint();

    QSpinBox* struts_;
    QDoubleSpinBox* radius_;
    QDoubleSpinBox* height_;
    QDoubleSpinBox* diameter_;
    QDoubleSpinBox* pretension_;
    QRadioButton* standing_;
    QRadioButton* hanging_;
    QLabel* hint_;
    QLabel* error_;
    physics::PrismResult result_;
};

} // namespace app
