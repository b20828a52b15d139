// SPDX-License-Identifier: Apache-2.0
#include "gui/wizards/GyroCalibrationWizard.hpp"

#include "devices/profile/ProfileTemplates.hpp"
#include "engine/Errors.hpp"
#include "engine/calib/CalibrationJson.hpp"
#include "engine/io/Import.hpp"

#include <QComboBox>
#include <QDir>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <cmath>

namespace rimu::gui {

namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

const char* axisName(uint8_t a) { return a == 0 ? "x" : (a == 1 ? "y" : "z"); }

const QColor kAxisColours[3] = {QColor(0xc0, 0x39, 0x2b), QColor(0x27, 0xae, 0x60), QColor(0x29, 0x80, 0xb9)};

}  // namespace

std::string gyroStreamFor(const engine::Recording& recording, const QString& sensor, QString* error) {
    const QString known = sensor == QLatin1String("lsm6ds33") || sensor == QLatin1String("bno055") ? sensor : QString();
    std::string key = engine::findCalibrationStream(recording, engine::CalibrationKind::Gyro, known);
    if (key.empty() && error != nullptr) {
        *error = known.isEmpty()
                     ? rimu::gui::GyroResultPage::tr("%1: no gyroscope stream (lsm6ds33, imu or bno055)")
                           .arg(qs(recording.path))
                     : rimu::gui::GyroResultPage::tr("%1: no %2 gyroscope stream").arg(qs(recording.path), known);
    }
    return key;
}

QJsonObject gyroCalibrationJson(const engine::GyroFitResult& r, const QString& file, const QString& device) {
    QJsonObject o = engine::gyroCalibrationJson(r, file);
    o.remove(QStringLiteral("ramps"));  // the wizard's file has never carried the per-ramp slopes
    o[QStringLiteral("device")] = device;
    return o;
}

QString gyroCalibrationPath(const QString& dir, const QString& device) {
    return QDir(dir).filePath(sanitizeDeviceId(device) + QStringLiteral(".gyro.json"));
}

// ---------------------------------------------------------------------------------------------------------------

GyroResultPage::GyroResultPage(const WizardContext& ctx, SourcePage* source, QComboBox* sensor, QWidget* parent)
    : ComputePage(parent), m_ctx(ctx), m_source(source), m_sensor(sensor) {
    setTitle(tr("Gyro calibration: bias and gain"));
    setSubTitle(
        tr("Mean readings of the constant-speed and rest windows against the commanded speed; the gain is "
           "1/|slope| of the driven axis, the bias the mean at rest."));
    setFinalPage(true);
    ValueGrid values(this);
    m_bias = values.add(tr("Bias (x, y, z), °/s:"), QStringLiteral("biasValue"), true);
    m_gain = values.add(tr("Gain of the driven axis:"), QStringLiteral("gainValue"), true);
    m_axis = values.add(tr("Driven:"), QStringLiteral("axisValue"), true);
    m_timing = values.add(tr("Timing:"), QStringLiteral("timingValue"), true);
    m_ramp = values.add(tr("Jig acceleration:"), QStringLiteral("rampValue"), true);
    resultsLayout()->addLayout(values.layout());
    m_warnings = new QLabel(this);
    m_warnings->setObjectName(QStringLiteral("warningsLabel"));
    m_warnings->setWordWrap(true);
    m_warnings->setStyleSheet(QStringLiteral("color: #b9770e;"));
    resultsLayout()->addWidget(m_warnings);

    auto* split = new QSplitter(Qt::Horizontal, this);
    m_plot = makePlot(QStringLiteral("gyroFitPlot"), split);
    m_plot->xAxis->setLabel(tr("commanded speed of the driven motor, °/s"));
    m_plot->yAxis->setLabel(tr("mean reading, °/s"));
    m_plot->legend->setVisible(true);
    auto* tabs = new QTabWidget(split);
    m_fits = makeTable(QStringLiteral("fitTable"),
                       {tr("axis"), tr("slope"), tr("± 95 %"), tr("offset, °/s"), tr("± 95 %"), tr("residual σ, °/s"),
                        tr("R²"), tr("gain"), tr("bias, °/s")},
                       tabs);
    tabs->addTab(m_fits, tr("Fit per axis"));
    m_windows = makeTable(QStringLiteral("windowTable"),
                          {tr("command"), tr("commanded, °/s"), tr("start, s"), tr("end, s"), tr("samples"),
                           tr("mean x"), tr("mean y"), tr("mean z")},
                          tabs);
    tabs->addTab(m_windows, tr("Windows"));
    split->addWidget(m_plot);
    split->addWidget(tabs);
    resultsLayout()->addWidget(split, 1);

    auto* save = new QFormLayout;
    m_device = new QLineEdit(this);
    m_device->setObjectName(QStringLiteral("deviceEdit"));
    save->addRow(tr("Device id:"), m_device);
    resultsLayout()->addLayout(save);
    connect(m_device, &QLineEdit::textChanged, this, [this] { refreshComplete(); });
}

void GyroResultPage::begin() {
    SourceSelector* source = m_source->source();
    if (source->isLive()) {
        runLive(source->liveProfile(), source->liveTarget(), QStringLiteral("gyro"),
                [this](const QString& path) { compute(path); });
    } else {
        compute(source->filePath());
    }
}

void GyroResultPage::compute(const QString& file) {
    const QString sensor = m_sensor->currentData().toString();
    auto out = std::make_shared<engine::GyroFitResult>();
    setStatus(tr("Fitting the speed steps of %1…").arg(QDir::toNativeSeparators(file)));
    runTask(
        [out, file, sensor](const std::atomic<bool>&, const TaskRunner::Progress& progress) {
            progress(0, 2, QCoreApplication::translate("rimu::gui::GyroResultPage", "Reading %1…").arg(file));
            const engine::Recording recording = engine::loadRecording(file.toStdString());
            QString error;
            const std::string stream = gyroStreamFor(recording, sensor, &error);
            if (stream.empty()) {
                throw engine::InputError(error.toStdString());
            }
            progress(1, 2, QCoreApplication::translate("rimu::gui::GyroResultPage", "Fitting…"));
            *out = engine::fitGyroSpeedSteps(recording, stream);
        },
        [this, out, file] {
            m_fit = std::move(*out);
            m_file = file;
        });
}

void GyroResultPage::clearResults() {
    m_fit = engine::GyroFitResult();
    m_savedPath.clear();
}

void GyroResultPage::showResults() {
    const engine::GyroFitResult& r = m_fit;
    setStatus(tr("Fitted %1 windows of %2 from %3.")
                  .arg(r.windows.size())
                  .arg(qs(r.stream), QDir::toNativeSeparators(m_file)));
    m_bias->setText(tr("%1 %2 %3 (± %4 %5 %6, %7)")
                        .arg(r.calibration.bias.x, 0, 'f', 4)
                        .arg(r.calibration.bias.y, 0, 'f', 4)
                        .arg(r.calibration.bias.z, 0, 'f', 4)
                        .arg(r.biasCi95.x, 0, 'f', 4)
                        .arg(r.biasCi95.y, 0, 'f', 4)
                        .arg(r.biasCi95.z, 0, 'f', 4)
                        .arg(r.biasFromRest ? tr("from %1 rest samples").arg(r.restSamples)
                                            : tr("from the fit's offset: the run has no rest")));
    m_gain->setText(tr("%1 ± %2 (%3 axis; the other axes are not excited: gain 1)")
                        .arg(r.calibration.gain[r.axis], 0, 'f', 6)
                        .arg(r.gainCi95[r.axis], 0, 'f', 6)
                        .arg(QString::fromLatin1(axisName(r.axis))));
    m_axis->setText(tr("the %1 motor, seen by the %2 axis (sign %3, %4)")
                        .arg(r.motor == core::motion::Motor::Base ? tr("base") : tr("top"))
                        .arg(QString::fromLatin1(axisName(r.axis)))
                        .arg(r.axisSign > 0 ? QStringLiteral("+1") : QStringLiteral("−1"))
                        .arg(r.axisDetected ? tr("detected") : tr("as given")));
    m_timing->setText(tr("t_recording = %1·t_jig %2 %3 s (correlation %4)")
                          .arg(r.clockRatio, 0, 'f', 6)
                          .arg(r.timeOffsetS < 0.0 ? QStringLiteral("−") : QStringLiteral("+"))
                          .arg(std::fabs(r.timeOffsetS), 0, 'f', 3)
                          .arg(std::fabs(r.correlation), 0, 'f', 4));
    m_ramp->setText(std::isfinite(r.rampAccelerationDps2) ? tr("%1 ± %2 °/s² over %3 ramps (as read: %4 ± %5)")
                                                                .arg(r.rampAccelerationDps2, 0, 'f', 2)
                                                                .arg(r.rampAccelerationCi95, 0, 'f', 2)
                                                                .arg(r.ramps.size())
                                                                .arg(r.rampAccelerationRawDps2, 0, 'f', 2)
                                                                .arg(r.rampAccelerationRawCi95, 0, 'f', 2)
                                                          : tr("no ramp long enough"));
    QStringList warnings;
    for (const std::string& w : r.warnings) {
        warnings << qs(w);
    }
    m_warnings->setText(warnings.join(QLatin1Char('\n')));
    m_warnings->setVisible(!warnings.isEmpty());

    m_fits->setRowCount(0);
    for (uint8_t a = 0; a < 3; ++a) {
        const engine::LineFit& f = r.fits[a];
        const int row = a;
        setCell(m_fits, row, 0, QString::fromLatin1(axisName(a)));
        setCell(m_fits, row, 1, QString::number(f.slope, 'f', 6));
        setCell(m_fits, row, 2, QString::number(f.slopeCi95, 'f', 6));
        setCell(m_fits, row, 3, QString::number(f.offset, 'f', 4));
        setCell(m_fits, row, 4, QString::number(f.offsetCi95, 'f', 4));
        setCell(m_fits, row, 5, QString::number(f.residualStd, 'f', 4));
        setCell(m_fits, row, 6, QString::number(f.rSquared, 'f', 6));
        setCell(m_fits, row, 7,
                r.gainKnown[a]
                    ? QStringLiteral("%1 ± %2").arg(r.calibration.gain[a], 0, 'f', 6).arg(r.gainCi95[a], 0, 'f', 6)
                    : tr("1 (not excited)"));
        setCell(m_fits, row, 8, QString::number(r.calibration.bias[a], 'f', 4));
    }
    m_windows->setRowCount(0);
    for (size_t i = 0; i < r.windows.size(); ++i) {
        const engine::GyroWindow& w = r.windows[i];
        const int row = static_cast<int>(i);
        setCell(m_windows, row, 0, w.command < 0 ? tr("rest") : tr("cmd %1").arg(w.command + 1));
        setCell(m_windows, row, 1, QString::number(w.commandedDps, 'f', 0));
        setCell(m_windows, row, 2, QString::number(w.start, 'f', 2));
        setCell(m_windows, row, 3, QString::number(w.end, 'f', 2));
        setCell(m_windows, row, 4, QString::number(w.samples));
        setCell(m_windows, row, 5, QString::number(w.mean.x, 'f', 3));
        setCell(m_windows, row, 6, QString::number(w.mean.y, 'f', 3));
        setCell(m_windows, row, 7, QString::number(w.mean.z, 'f', 3));
    }

    m_plot->clearGraphs();
    double vMin = 0.0;
    double vMax = 0.0;
    for (const engine::GyroWindow& w : r.windows) {
        vMin = std::min(vMin, w.commandedDps);
        vMax = std::max(vMax, w.commandedDps);
    }
    for (uint8_t a = 0; a < 3; ++a) {
        QVector<double> x;
        QVector<double> y;
        for (const engine::GyroWindow& w : r.windows) {
            x << w.commandedDps;
            y << w.mean[a];
        }
        QCPGraph* points = m_plot->addGraph();
        points->setName(tr("%1 axis").arg(QString::fromLatin1(axisName(a))));
        points->setLineStyle(QCPGraph::lsNone);
        points->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, kAxisColours[a], 6));
        points->setData(x, y);
        QCPGraph* line = m_plot->addGraph();
        line->removeFromLegend();
        line->setPen(QPen(kAxisColours[a], 1.5));
        const engine::LineFit& f = r.fits[a];
        line->setData(QVector<double>{vMin, vMax},
                      QVector<double>{f.slope * vMin + f.offset, f.slope * vMax + f.offset});
    }
    m_plot->rescaleAxes();
    m_plot->replot();
    if (m_device->text().trimmed().isEmpty()) {
        m_device->setText(QStringLiteral("rimu-") + engine::calibrationSensorOf(r.stream));
    }
}

bool GyroResultPage::acceptable() const { return !sanitizeDeviceId(m_device->text()).isEmpty(); }

bool GyroResultPage::validatePage() {
    if (!isComplete()) {
        return false;
    }
    QString error;
    const QString dir = ensureCalibrationDir(m_ctx.calibrationDir, &error);
    const QString path = dir.isEmpty() ? QString() : gyroCalibrationPath(dir, m_device->text());
    if (dir.isEmpty() || !writeJsonFile(path,
                                        QJsonDocument(gyroCalibrationJson(m_fit, m_file, m_device->text().trimmed()))
                                            .toJson(QJsonDocument::Indented),
                                        &error)) {
        showError(error);
        return false;
    }
    m_savedPath = path;
    return true;
}

// ---------------------------------------------------------------------------------------------------------------

GyroCalibrationWizard::GyroCalibrationWizard(const WizardContext& ctx, QWidget* parent) : QWizard(parent) {
    setWindowTitle(tr("Gyro calibration"));
    setObjectName(QStringLiteral("gyroCalibrationWizard"));
    m_source = new SourcePage(tr("Gyro calibration: data"),
                              tr("A jig run in which one motor turns at a sequence of constant speeds "
                                 "(giro_test_filt2), recorded or run now."),
                              this);
    m_source->addSource(new SourceSelector(tr("Speed-step run"), ctx.sessionFiles, devices::gyroSpeedSteps(),
                                           devices::templateDescription(QStringLiteral("gyro-steps"))));
    auto* sensor = new QComboBox(m_source);
    sensor->setObjectName(QStringLiteral("sensorCombo"));
    sensor->addItem(tr("automatic (LSM6DS33 first)"), QString());
    sensor->addItem(QStringLiteral("LSM6DS33"), QStringLiteral("lsm6ds33"));
    sensor->addItem(QStringLiteral("BNO055"), QStringLiteral("bno055"));
    m_source->addRow(tr("Gyroscope:"), sensor);
    m_result = new GyroResultPage(ctx, m_source, sensor, this);
    addPage(m_source);
    addPage(m_result);
    resize(1000, 720);
}

}  // namespace rimu::gui
