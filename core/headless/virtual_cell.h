#pragma once
/// The whole pick-and-place cell assembled on the virtual rig, through exactly the paths real hardware
/// uses: the drives over Modbus RTU on the rig's pseudo-terminals (MotionThread), the IO board's real
/// firmware over its serial port (SerialIoBoard), the rendered camera through the capture and vision
/// threads, the calibration chain from the store (commissioned on first use), the cell controller and
/// the production database. The headless run, the benchmark, the tests and the GUI all start it the
/// same way.

#include "core/headless/cell_assembly.h"
#include "core/headless/rig_stall_watch.h"
#include "core/rig/assembly/virtual_rig.h"
#include "core/rig/camera/rig_camera.h"

#include <QString>

#include <functional>
#include <memory>

namespace deltapick::headless {

struct VirtualCellOptions
{
    double beltSpeed = 0.15;         ///< [m/s]
    double partRate = 0.5;           ///< mean arrivals [1/s]
    std::uint64_t parts = 0;         ///< stop spawning after this many (0 = endless)
    std::uint64_t seed = 1;
    /// One RS485 adapter per drive by default: 14 ms control cycles instead of 57 ms on one shared
    /// bus, which halves the touchdown error on a moving belt (docs/cell.md).
    rig::BusTopology topology = rig::BusTopology::BusPerDrive;
    QString calibrationDirectory;    ///< empty: files::userDataDirectory()/virtual-cell-calibration
    QString databasePath;            ///< empty: no database
    QString faultRecordingDirectory; ///< empty: files::userDataDirectory()/fault-recordings
    bool keepImages = false;         ///< vision results carry their frame (the GUI's live view)
    /// Frame rate of the rendered camera [1/s]; 0: the rig's camera (30 fps). Lower it where rendering and
    /// vision do not keep up (an ASan build on two cores, docs/reliability.md "## Soak").
    double cameraFps = 0.0;
    /// Production speed override (0, 1]: the pick cycle's moves take 1/override of their planned time, as
    /// on a robot controller's override (a slow PC keeps its following error inside the limit).
    double speedOverride = 1.0;
    /// Applied to the cell's configuration last, before the cell is built (tests and tools that need a
    /// setting the options above do not carry).
    std::function<void(cell::CellConfig &)> tuneCell;
};

class VirtualCell final : public CellAssembly
{
    Q_OBJECT

public:
    explicit VirtualCell(VirtualCellOptions options, QObject *parent = nullptr);
    ~VirtualCell() override;

    /// Starts the rig and every device thread and builds the cell controller (not yet started).
    /// False with a reason on failure (no IO-board firmware in this build, a pty, the calibration).
    bool open(QString *error) override;
    void close() override;

    [[nodiscard]] bool isSimulated() const override { return true; }
    [[nodiscard]] QString devicesDescription() const override;
    [[nodiscard]] double beltWidth() const override;

    [[nodiscard]] rig::VirtualRig *rig() const { return m_rig.get(); }
    /// Machine stalls reported so far (RigStallWatch); 0 before open().
    [[nodiscard]] std::uint64_t machineStalls() const { return m_stallWatch ? m_stallWatch->reported() : m_machineStalls; }
    /// Reports of the host's steal time so far (RigStallWatch); 0 outside a virtual machine.
    [[nodiscard]] std::uint64_t hostStealReports() const { return m_stallWatch ? m_stallWatch->stealReports() : 0; }
    [[nodiscard]] vision::RenderedCamera *camera() const { return m_camera; }
    [[nodiscard]] const VirtualCellOptions &options() const { return m_options; }

private:
    [[nodiscard]] cell::CellConfig cellConfig() const;

    VirtualCellOptions m_options;
    std::unique_ptr<rig::VirtualRig> m_rig;
    std::unique_ptr<RigStallWatch> m_stallWatch; ///< "machine stall" warnings and alarms while it runs
    rig::RigCameraSettings m_cameraSettings;
    vision::RenderedCamera *m_camera = nullptr; ///< owned by m_capture
    std::vector<QString> m_classNames;
    std::uint64_t m_machineStalls = 0; ///< kept when the watch ends at close()
};

} // namespace deltapick::headless
