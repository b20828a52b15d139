// SPDX-License-Identifier: Apache-2.0
#include "gui/wizards/MagCalibrationWizard.hpp"

#include "engine/Errors.hpp"
#include "engine/calib/CalibrationJson.hpp"
#include "engine/io/Import.hpp"

#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

namespace rimu::gui {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMapColumns = 72;  // 5° cells: finer than the 20° regions, so every region shows its shape
constexpr int kMapRows = 36;

QString qs(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

QStringList magAcceptanceProblems(const engine::MagFitResult& fit, const MagAcceptance& a) {
    QStringList problems;
    if (fit.coverage.fraction < a.minCoverage) {
        problems << rimu::gui::MagResultPage::tr(
                        "Coverage %1 % is below %2 %: turn the board so that the grey regions of the map fill.")
                        .arg(100.0 * fit.coverage.fraction, 0, 'f', 1)
                        .arg(100.0 * a.minCoverage, 0, 'f', 0);
    }
    if (fit.coverage.largestGapDeg > a.maxGapDeg) {
        problems << rimu::gui::MagResultPage::tr(
                        "The largest gap (%1°) is wider than %2°: point the board towards the marked direction.")
                        .arg(fit.coverage.largestGapDeg, 0, 'f', 1)
                        .arg(a.maxGapDeg, 0, 'f', 0);
    }
    if (!(fit.calibration.residual <= a.maxResidual)) {
        problems << rimu::gui::MagResultPage::tr(
                        "The fit residual %1 is above %2: the samples do not lie on one ellipsoid (a disturbance, a "
                        "moving magnet, or saturated readings).")
                        .arg(fit.calibration.residual, 0, 'f', 5)
                        .arg(a.maxResidual, 0, 'f', 3);
    }
    return problems;
}

std::string magStreamFor(const engine::Recording& recording, const QString& sensor, QString* error) {
    const QString known = sensor == QLatin1String("lis3mdl") || sensor == QLatin1String("bno055") ? sensor : QString();
    std::string key = engine::findCalibrationStream(recording, engine::CalibrationKind::Mag, known);
    if (key.empty() && error != nullptr) {
        *error = known.isEmpty()
                     ? rimu::gui::MagResultPage::tr("%1: no magnetometer stream (lis3mdl, imu or bno055)")
                           .arg(qs(recording.path))
                     : rimu::gui::MagResultPage::tr("%1: no %2 magnetometer stream").arg(qs(recording.path), known);
    }
    return key;
}

QJsonObject magCalibrationJson(const engine::MagFitResult& r, const QString& file, const std::string& stream,
                               const std::string& unit, const QString& device) {
    QJsonObject o = engine::magCalibrationJson(r, file, stream, unit);
    o[QStringLiteral("device")] = device;
    return o;
}

QString magCalibrationPath(const QString& dir, const QString& device) {
    return QDir(dir).filePath(sanitizeDeviceId(device) + QStringLiteral(".mag.json"));
}

devices::MotionProfile magRotationProfile() {
    devices::MotionProfile p;
    p.name = QCoreApplication::translate("rimu::gui::MagSourcePage", "Magnetometer sphere sweep");
    p.commands.push_back(devices::ProfileCommand::wait(2000.0));
    for (int step = 0; step < 18; ++step) {
        const double base = step % 2 == 0 ? 360.0 : -360.0;  // alternate: the base may not wind up beyond ±720°
        p.commands.push_back(
            devices::ProfileCommand::move(devices::MotorPart::move(base, 180.0), devices::MotorPart::still()));
        p.commands.push_back(
            devices::ProfileCommand::move(devices::MotorPart::still(), devices::MotorPart::move(20.0, 60.0)));
    }
    return p;
}

// ---------------------------------------------------------------------------------------------------------------

MagSourcePage::MagSourcePage(const WizardContext& ctx, QWidget* parent) : QWizardPage(parent) {
    setTitle(tr("Magnetometer calibration: data"));
    setSubTitle(
        tr("Fit the hard- and soft-iron calibration m_cal = Ca·m + Cb to a recording in which the board "
           "pointed in every direction, or run a sphere sweep on the jig now."));
    auto* layout = new QVBoxLayout(this);
    m_source = new SourceSelector(tr("Data"), ctx.sessionFiles, magRotationProfile(),
                                  tr("The top turns through a full circle in 20° steps; the base turns a full circle "
                                     "at every step."),
                                  this);
    layout->addWidget(m_source);
    auto* form = new QFormLayout;
    m_sensor = new QComboBox(this);
    m_sensor->setObjectName(QStringLiteral("sensorCombo"));
    m_sensor->addItem(tr("automatic (LIS3MDL first)"), QString());
    m_sensor->addItem(QStringLiteral("LIS3MDL"), QStringLiteral("lis3mdl"));
    m_sensor->addItem(QStringLiteral("BNO055"), QStringLiteral("bno055"));
    form->addRow(tr("Magnetometer:"), m_sensor);
    layout->addLayout(form);
    m_problem = new QLabel(this);
    m_problem->setObjectName(QStringLiteral("problemLabel"));
    m_problem->setWordWrap(true);
    layout->addWidget(m_problem);
    layout->addStretch(1);
    connect(m_source, &SourceSelector::changed, this, [this] {
        m_problem->setText(m_source->problem());
        emit completeChanged();
    });
    m_problem->setText(m_source->problem());
}

bool MagSourcePage::isComplete() const { return m_source->problem().isEmpty(); }

QString MagSourcePage::sensor() const { return m_sensor->currentData().toString(); }

// ---------------------------------------------------------------------------------------------------------------

MagResultPage::MagResultPage(const WizardContext& ctx, MagSourcePage* source, QWidget* parent)
    : ComputePage(parent), m_ctx(ctx), m_sourcePage(source) {
    setTitle(tr("Magnetometer calibration: fit and coverage"));
    setSubTitle(
        tr("Every grey region of the map is a direction the field was never seen from; the fit is only "
           "trustworthy where the map is coloured."));
    setFinalPage(true);

    ValueGrid values(this);
    m_coverage = values.add(tr("Sphere coverage:"), QStringLiteral("coverageValue"));
    m_gap = values.add(tr("Largest gap:"), QStringLiteral("gapValue"));
    m_residual = values.add(tr("Fit residual (RMS of |m_cal| − 1):"), QStringLiteral("residualValue"));
    m_samples = values.add(tr("Samples:"), QStringLiteral("samplesValue"));
    m_matrix = values.add(tr("Ca, Cb:"), QStringLiteral("matrixValue"));
    resultsLayout()->addLayout(values.layout());

    auto* plots = new QHBoxLayout;
    m_map = makePlot(QStringLiteral("coverageMap"), this);
    m_map->xAxis->setLabel(tr("longitude of the field direction, °"));
    m_map->yAxis->setLabel(tr("latitude, °"));
    m_map->xAxis->setRange(-180.0, 180.0);
    m_map->yAxis->setRange(-90.0, 90.0);
    m_colorMap = new QCPColorMap(m_map->xAxis, m_map->yAxis);
    m_colorMap->data()->setSize(kMapColumns, kMapRows);
    m_colorMap->data()->setRange(QCPRange(-180.0 + 2.5, 180.0 - 2.5), QCPRange(-90.0 + 2.5, 90.0 - 2.5));
    QCPColorGradient gradient;
    gradient.clearColorStops();
    gradient.setColorStopAt(0.0, QColor(0xd0, 0xd0, 0xd0));
    gradient.setColorStopAt(0.02, QColor(0x2c, 0x7b, 0xb6));
    gradient.setColorStopAt(0.5, QColor(0x1a, 0x96, 0x41));
    gradient.setColorStopAt(1.0, QColor(0xfd, 0xae, 0x61));
    m_colorMap->setInterpolate(false);
    auto* scale = new QCPColorScale(m_map);
    m_map->plotLayout()->addElement(0, 1, scale);
    scale->setLabel(tr("log₁₀(1 + samples) per region"));
    m_colorMap->setColorScale(scale);  // takes the scale's gradient: set ours after
    m_colorMap->setGradient(gradient);
    plots->addWidget(m_map, 3);
    auto* normColumn = new QVBoxLayout;
    m_before = makePlot(QStringLiteral("normBeforePlot"), this);
    m_before->xAxis->setLabel(tr("time, s"));
    m_before->yAxis->setLabel(tr("before: |m|"));
    m_before->addGraph()->setPen(QPen(QColor(0xc0, 0x39, 0x2b)));
    normColumn->addWidget(m_before);
    m_norms = makePlot(QStringLiteral("normPlot"), this);
    m_norms->xAxis->setLabel(tr("time, s"));
    m_norms->yAxis->setLabel(tr("after: |Ca·m + Cb|"));
    m_norms->addGraph()->setPen(QPen(QColor(0x27, 0x60, 0xae)));
    normColumn->addWidget(m_norms);
    plots->addLayout(normColumn, 2);
    resultsLayout()->addLayout(plots, 1);

    m_verdict = new QLabel(this);
    m_verdict->setObjectName(QStringLiteral("acceptanceLabel"));
    m_verdict->setWordWrap(true);
    resultsLayout()->addWidget(m_verdict);
    auto* save = new QFormLayout;
    m_device = new QLineEdit(this);
    m_device->setObjectName(QStringLiteral("deviceEdit"));
    save->addRow(tr("Device id:"), m_device);
    m_target = new QLabel(this);
    m_target->setObjectName(QStringLiteral("targetLabel"));
    save->addRow(tr("Saved to:"), m_target);
    resultsLayout()->addLayout(save);
    connect(m_device, &QLineEdit::textChanged, this, [this] { updateAcceptance(); });
}

void MagResultPage::setAcceptance(const MagAcceptance& acceptance) {
    m_acceptance = acceptance;
    updateAcceptance();
}

void MagResultPage::begin() {
    SourceSelector* source = m_sourcePage->source();
    if (source->isLive()) {
        runLive(source->liveProfile(), source->liveTarget(), QStringLiteral("mag"),
                [this](const QString& path) { compute(path); });
    } else {
        compute(source->filePath());
    }
}

void MagResultPage::compute(const QString& file) {
    const QString sensor = m_sourcePage->sensor();
    auto out = std::make_shared<MagWizardResult>();
    setStatus(tr("Fitting the ellipsoid to %1…").arg(QDir::toNativeSeparators(file)));
    runTask(
        [out, file, sensor](const std::atomic<bool>&, const TaskRunner::Progress& progress) {
            progress(0, 3, QCoreApplication::translate("rimu::gui::MagResultPage", "Reading %1…").arg(file));
            const engine::Recording recording = engine::loadRecording(file.toStdString());
            QString error;
            const std::string stream = magStreamFor(recording, sensor, &error);
            if (stream.empty()) {
                throw engine::InputError(error.toStdString());
            }
            progress(1, 3, QCoreApplication::translate("rimu::gui::MagResultPage", "Fitting…"));
            out->fit = engine::fitMagCalibration(recording, stream);
            out->file = file;
            out->stream = stream;
            const engine::Stream3& s = *recording.stream(stream);
            out->unit = s.unit;
            for (size_t k = 0; k < s.values.size(); ++k) {
                if (!s.valid.empty() && s.valid[k] == 0) {
                    continue;
                }
                const engine::Vec3& m = s.values[k];
                out->time.push_back(k < recording.time.size() ? recording.time[k]
                                                              : static_cast<double>(k) / std::max(1.0, s.rateHz));
                out->before.push_back(m.norm());
                out->after.push_back(out->fit.calibration.apply(m).norm());
            }
            progress(3, 3, QString());
        },
        [this, out] { m_result = std::move(*out); });
}

void MagResultPage::clearResults() {
    m_result = MagWizardResult();
    m_savedPath.clear();
}

void MagResultPage::showResults() {
    const engine::MagFitResult& fit = m_result.fit;
    const engine::SphereCoverage& c = fit.coverage;
    setStatus(tr("Fitted %1 samples of %2 from %3.")
                  .arg(fit.samples)
                  .arg(qs(m_result.stream), QDir::toNativeSeparators(m_result.file)));
    m_coverage->setText(
        tr("%1 % (%2 of %3 equal-area regions)").arg(100.0 * c.fraction, 0, 'f', 1).arg(c.regionsHit).arg(c.regions));
    const double gapLat = std::asin(std::clamp(c.largestGapCentre.z, -1.0, 1.0)) * 180.0 / kPi;
    const double gapLon = std::atan2(c.largestGapCentre.y, c.largestGapCentre.x) * 180.0 / kPi;
    m_gap->setText(tr("%1° (a cap around latitude %2°, longitude %3°)")
                       .arg(c.largestGapDeg, 0, 'f', 1)
                       .arg(gapLat, 0, 'f', 0)
                       .arg(gapLon, 0, 'f', 0));
    m_residual->setText(tr("%1 (max %2)").arg(fit.calibration.residual, 0, 'f', 5).arg(fit.residualMax, 0, 'f', 4));
    m_samples->setText(tr("%1 fitted, %2 flagged invalid; field radius %3 %4")
                           .arg(fit.samples)
                           .arg(fit.skippedInvalid)
                           .arg(fit.fieldRadius, 0, 'g', 5)
                           .arg(qs(m_result.unit)));
    const auto row = [&](uint8_t i) {
        return QStringLiteral("[%1 %2 %3]")
            .arg(fit.calibration.ca(i, 0), 0, 'f', 5)
            .arg(fit.calibration.ca(i, 1), 0, 'f', 5)
            .arg(fit.calibration.ca(i, 2), 0, 'f', 5);
    };
    m_matrix->setText(QStringLiteral("Ca = [%1; %2; %3], Cb = [%4 %5 %6]")
                          .arg(row(0), row(1), row(2))
                          .arg(fit.calibration.cb.x, 0, 'f', 5)
                          .arg(fit.calibration.cb.y, 0, 'f', 5)
                          .arg(fit.calibration.cb.z, 0, 'f', 5));

    // The map: every 5° cell coloured by the count of the engine's region that holds its centre.
    const engine::SpherePartition partition(c.regions);
    double maxValue = 1.0;
    for (int ix = 0; ix < kMapColumns; ++ix) {
        for (int iy = 0; iy < kMapRows; ++iy) {
            double lon = 0.0;
            double lat = 0.0;
            m_colorMap->data()->cellToCoord(ix, iy, &lon, &lat);
            const double la = lat * kPi / 180.0;
            const double lo = lon * kPi / 180.0;
            const engine::Vec3 d{std::cos(la) * std::cos(lo), std::cos(la) * std::sin(lo), std::sin(la)};
            const uint32_t region = partition.regionOf(d);
            const uint32_t hits = region < c.hits.size() ? c.hits[region] : 0u;
            const double v = std::log10(1.0 + static_cast<double>(hits));
            maxValue = std::max(maxValue, v);
            m_colorMap->data()->setCell(ix, iy, v);
        }
    }
    m_colorMap->setDataRange(QCPRange(0.0, maxValue));
    m_map->clearItems();
    auto* marker = new QCPItemText(m_map);
    marker->position->setCoords(gapLon, gapLat);
    marker->setText(tr("✕ largest gap"));
    marker->setColor(QColor(0xc0, 0x39, 0x2b));
    marker->setFont(QFont(font().family(), font().pointSize(), QFont::Bold));
    m_map->replot();

    QVector<double> t(static_cast<int>(m_result.time.size()));
    std::copy(m_result.time.begin(), m_result.time.end(), t.begin());
    QVector<double> before(t.size());
    std::copy(m_result.before.begin(), m_result.before.end(), before.begin());
    QVector<double> after(t.size());
    std::copy(m_result.after.begin(), m_result.after.end(), after.begin());
    m_before->graph(0)->setData(t, before, true);
    m_before->yAxis->setLabel(tr("before: |m|, %1").arg(qs(m_result.unit)));
    m_before->rescaleAxes();
    m_before->replot();
    m_norms->graph(0)->setData(t, after, true);
    m_norms->rescaleAxes();
    m_norms->yAxis->setRange(m_norms->yAxis->range().lower - 0.02, m_norms->yAxis->range().upper + 0.02);
    m_norms->replot();

    if (m_device->text().trimmed().isEmpty()) {
        m_device->setText(QStringLiteral("rimu-") + engine::calibrationSensorOf(m_result.stream));
    }
    updateAcceptance();
}

bool MagResultPage::acceptable() const {
    return isDone() && magAcceptanceProblems(m_result.fit, m_acceptance).isEmpty() &&
           !sanitizeDeviceId(m_device->text()).isEmpty();
}

void MagResultPage::updateAcceptance() {
    if (!isDone()) {
        return;
    }
    QStringList problems = magAcceptanceProblems(m_result.fit, m_acceptance);
    if (sanitizeDeviceId(m_device->text()).isEmpty()) {
        problems << tr("Enter the device id the calibration belongs to.");
    }
    if (problems.isEmpty()) {
        m_verdict->setStyleSheet(QStringLiteral("color: #1e8449;"));
        m_verdict->setText(tr("Coverage and fit are good: Finish saves the calibration."));
    } else {
        m_verdict->setStyleSheet(QStringLiteral("color: #c0392b;"));
        m_verdict->setText(tr("Finish is disabled: %1").arg(problems.join(QLatin1Char(' '))));
    }
    const QString dir = m_ctx.calibrationDir.isEmpty() ? QDir::currentPath() : m_ctx.calibrationDir;
    m_target->setText(QDir::toNativeSeparators(magCalibrationPath(dir, m_device->text())));
    refreshComplete();
}

bool MagResultPage::validatePage() {
    if (!acceptable()) {
        return false;
    }
    QString error;
    const QString dir = ensureCalibrationDir(m_ctx.calibrationDir, &error);
    if (dir.isEmpty()) {
        showError(error);
        return false;
    }
    const QString path = magCalibrationPath(dir, m_device->text());
    const QJsonObject json =
        magCalibrationJson(m_result.fit, m_result.file, m_result.stream, m_result.unit, m_device->text().trimmed());
    if (!writeJsonFile(path, QJsonDocument(json).toJson(QJsonDocument::Indented), &error)) {
        showError(error);
        return false;
    }
    m_savedPath = path;
    return true;
}

// ---------------------------------------------------------------------------------------------------------------

MagCalibrationWizard::MagCalibrationWizard(const WizardContext& ctx, QWidget* parent) : QWizard(parent) {
    setWindowTitle(tr("Magnetometer calibration"));
    setObjectName(QStringLiteral("magCalibrationWizard"));
    m_source = new MagSourcePage(ctx, this);
    m_result = new MagResultPage(ctx, m_source, this);
    addPage(m_source);
    addPage(m_result);
    resize(1000, 720);
}

}  // namespace rimu::gui
