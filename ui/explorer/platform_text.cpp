#include "ui/explorer/platform_text.h"

namespace deltapick::ui {

using kinematics::PlatformKind;

QString PlatformText::name(PlatformKind kind)
{
    switch (kind) {
    case PlatformKind::ArticulatedPlate: return tr("Articulated plate (default)");
    case PlatformKind::PaperRigid: return tr("Paper rigid plate (reproduction only)");
    case PlatformKind::ThreeArmsRotary: return tr("Three arms + rotary axis");
    }
    return QString::fromLatin1(kinematics::platformKindName(kind));
}

QString PlatformText::toolTip(PlatformKind kind)
{
    switch (kind) {
    case PlatformKind::ArticulatedPlate:
        return tr("Par4-like travelling plate: two translating bars joined by a parallelogram that turns "
                  "the tool through a gear ratio. The physically valid 4-DOF model and the default.");
    case PlatformKind::PaperRigid:
        return tr("The paper's rigid plate on four single rods. For reproducing the paper only: on a real "
                  "mechanism this model cannot make the tool rotation φ controllable (parallel singularity "
                  "everywhere), so it has no usable workspace.");
    case PlatformKind::ThreeArmsRotary:
        return tr("Classic three-arm delta for x, y, z plus a separate rotary axis for φ (θ4 = φ + offset).");
    }
    return {};
}

} // namespace deltapick::ui
