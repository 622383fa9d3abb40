#include "ui/reports/session_report.hpp"

#include "ui/charts/decimator.hpp"
#include "ui/reports/session_summary.hpp"
#include "ui/widgets/event_labels.hpp"

#include <QBuffer>
#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QFontMetricsF>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>
#include <QSaveFile>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace genu::ui {

namespace {

constexpr int kResolution = 300; // dots per inch of the PDF's coordinate system
constexpr double kMarginMm = 15.0;

// Colour-blind-safe (Okabe-Ito) series colours; the report is printed on white.
const QColor kSeriesColours[] = {
    QColor(0, 114, 178), QColor(213, 94, 0), QColor(0, 158, 115), QColor(204, 121, 167)};

struct PlotSeries {
    QString name;
    std::vector<QPointF> points;
};

struct PlotSpec {
    QString title;
    QString unit;
    std::vector<PlotSeries> series;
    std::vector<QPointF> bandLower; // a shaded band (the estimate +- sigma), may be empty
    std::vector<QPointF> bandUpper;
};

QString number(double v, int decimals) { return QString::number(v, 'f', decimals); }

// 1, 2 or 5 times a power of ten, about range / 5.
double tickStep(double range)
{
    if (!(range > 0.0)) {
        return 1.0;
    }
    const double raw = range / 5.0;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / power;
    return power * (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0);
}

class Renderer {
    Q_DECLARE_TR_FUNCTIONS(genu::ui::SessionReport)
public:
    Renderer(QPdfWriter& writer, const SessionReportData& data, int totalPages)
        : writer_(writer), data_(data), totalPages_(totalPages)
    {
    }

    int render()
    {
        if (!painter_.begin(&writer_)) {
            throw std::runtime_error("the PDF could not be started");
        }
        width_ = writer_.width();
        height_ = writer_.height();
        const SessionSummary summary =
            summariseSession(data_.session, data_.events, data_.samples, data_.legMassScale);
        pageHeader(true);
        identification();
        summaryTables(summary);
        newPage();
        plots();
        eventsAndNotes();
        signature();
        footer();
        painter_.end();
        return page_;
    }

private:
    double mm(double v) const { return v * kResolution / 25.4; }

    void setFont(double points, bool bold = false)
    {
        QFont f = painter_.font();
        f.setPointSizeF(points);
        f.setBold(bold);
        painter_.setFont(f);
    }
    double lineHeight() const { return QFontMetricsF(painter_.font(), &writer_).height() * 1.35; }

    void footer()
    {
        setFont(8);
        painter_.setPen(Qt::darkGray);
        const double y = height_ - lineHeight();
        const QString left = tr("%1, session %2, generated %3")
                                 .arg(data_.clinicName)
                                 .arg(data_.session.id)
                                 .arg(generatedAt_);
        painter_.drawText(
            QRectF(0, y, width_ * 0.75, lineHeight()), Qt::AlignLeft | Qt::AlignVCenter, left);
        painter_.drawText(QRectF(0, y, width_, lineHeight()), Qt::AlignRight | Qt::AlignVCenter,
            totalPages_ > 0 ? tr("Page %1 of %2").arg(page_).arg(totalPages_)
                            : tr("Page %1").arg(page_));
        painter_.setPen(Qt::black);
    }

    void newPage()
    {
        footer();
        writer_.newPage();
        ++page_;
        y_ = 0.0;
        pageHeader(false);
    }

    // Room for H more: a new page when it does not fit above the footer.
    void ensure(double h)
    {
        if (y_ + h > height_ - 2.0 * lineHeight()) {
            newPage();
        }
    }

    void pageHeader(bool first)
    {
        painter_.setPen(Qt::black);
        if (first) {
            setFont(16, true);
            const double h = lineHeight();
            painter_.drawText(
                QRectF(0, y_, width_, h), Qt::AlignLeft | Qt::AlignVCenter, data_.clinicName);
            y_ += h;
            setFont(12);
            painter_.drawText(QRectF(0, y_, width_, lineHeight()), Qt::AlignLeft | Qt::AlignVCenter,
                tr("Knee rehabilitation session report"));
            y_ += lineHeight();
        } else {
            setFont(9);
            painter_.drawText(QRectF(0, y_, width_, lineHeight()), Qt::AlignLeft | Qt::AlignVCenter,
                tr("%1: session %2, %3")
                    .arg(data_.clinicName)
                    .arg(data_.session.id)
                    .arg(data_.patient));
            y_ += lineHeight();
        }
        painter_.drawLine(QPointF(0, y_), QPointF(width_, y_));
        y_ += mm(3);
    }

    void heading(const QString& text)
    {
        setFont(12, true);
        ensure(3.0 * lineHeight());
        y_ += mm(2);
        painter_.drawText(
            QRectF(0, y_, width_, lineHeight()), Qt::AlignLeft | Qt::AlignVCenter, text);
        y_ += lineHeight();
        setFont(9);
    }

    // Rows of cells; widths are fractions of the page width. The header row repeats after a page
    // break.
    void table(const QStringList& header, const std::vector<QStringList>& rows,
        const std::vector<double>& widths)
    {
        setFont(9);
        const double h = lineHeight();
        auto drawRow = [&](const QStringList& cells, bool bold) {
            setFont(9, bold);
            double x = 0.0;
            for (int c = 0; c < cells.size() && static_cast<std::size_t>(c) < widths.size(); ++c) {
                const double w = widths[static_cast<std::size_t>(c)] * width_;
                painter_.drawText(QRectF(x + mm(1), y_, w - mm(2), h),
                    Qt::AlignLeft | Qt::AlignVCenter | Qt::TextSingleLine,
                    QFontMetricsF(painter_.font(), &writer_)
                        .elidedText(cells[c], Qt::ElideRight, w - mm(2)));
                x += w;
            }
            y_ += h;
            painter_.setPen(Qt::lightGray);
            painter_.drawLine(QPointF(0, y_), QPointF(width_, y_));
            painter_.setPen(Qt::black);
        };
        ensure(2.0 * h);
        if (!header.isEmpty()) {
            drawRow(header, true);
        }
        for (const QStringList& row : rows) {
            if (y_ + h > height_ - 2.0 * lineHeight()) {
                newPage();
                if (!header.isEmpty()) {
                    drawRow(header, true);
                }
            }
            drawRow(row, false);
        }
        setFont(9);
        y_ += mm(2);
    }

    QString windowText() const
    {
        const clinical::TimeWindow& w = data_.window;
        if (!w.from && !w.to) {
            return tr("whole session");
        }
        return tr("%1 s to %2 s")
            .arg(w.from ? number(*w.from, 2) : tr("start"))
            .arg(w.to ? number(*w.to, 2) : tr("end"));
    }

    void identification()
    {
        const clinical::SessionRecord& s = data_.session;
        heading(tr("Patient and session"));
        std::vector<QStringList> rows{
            {data_.pseudonymised ? tr("Patient (pseudonymised)") : tr("Patient"), data_.patient},
            {tr("Session"),
                tr("%1, %2").arg(s.id).arg(QString::fromStdString(clinical::statusName(s.status)))},
            {tr("Protocol"),
                tr("%1, version %2")
                    .arg(QString::fromStdString(s.protocol))
                    .arg(s.protocolVersion)},
            {tr("Side"), QString::fromStdString(s.side)},
            {tr("Therapist"), QString::fromStdString(s.therapist)},
            {tr("Started / ended"),
                tr("%1 / %2").arg(QString::fromStdString(s.startedAt),
                    s.endedAt.empty() ? tr("-") : QString::fromStdString(s.endedAt))},
            {tr("Estimator"), QString::fromStdString(s.estimator)},
            {tr("Control rate"), tr("%1 Hz").arg(s.rateHz)},
            {tr("Software"), QString::fromStdString(s.softwareVersion)},
            {tr("Report covers"), windowText()},
        };
        table({}, rows, {0.3, 0.7});
    }

    void summaryTables(const SessionSummary& summary)
    {
        heading(tr("Summary"));
        const QString legMass = legMassText(summary);
        std::vector<QStringList> rows{
            {tr("Duration"), tr("%1 s").arg(number(summary.durationS, 1))},
            {tr("Samples"), QString::number(summary.samples)},
            {tr("Completed repetitions"),
                summary.repetitions ? QString::number(*summary.repetitions) : tr("not recorded")},
            {tr("Leg mass"), legMass},
            {tr("Alarms"), tr("%1 (%2 high priority)").arg(summary.alarms).arg(summary.highAlarms)},
            {tr("Saturated ticks"), QString::number(summary.saturatedSamples)},
        };
        if (!data_.legMassNote.isEmpty()) {
            rows.push_back({tr("Leg-mass scale"), data_.legMassNote});
        }
        if (const QString guidance = guidanceText(summary); !guidance.isEmpty()) {
            rows.push_back({tr("Guidance"), guidance});
        }
        if (const QString effort = effortText(summary); !effort.isEmpty()) {
            rows.push_back({tr("Patient effort along the path"), effort});
        }
        if (const QString isokinetic = isokineticText(summary); !isokinetic.isEmpty()) {
            rows.push_back({tr("Isokinetic load range"), isokinetic});
        }
        table({}, rows, {0.3, 0.7});
        if (summary.effort.values && !summary.effort.values->repetitions.empty()) {
            // As a dynamometer reports it (docs/active-exercises.md).
            heading(tr("Patient effort per repetition"));
            std::vector<QStringList> reps;
            for (const clinical::RecordedRepetitionEffort& r : summary.effort.values->repetitions) {
                reps.push_back({QString::number(r.index + 1), number(r.peakAssistingN, 1),
                    number(r.peakResistingN, 1), number(r.workJ, 2)});
            }
            table({tr("Repetition"), tr("Helping, peak (N)"), tr("Resisting, peak (N)"),
                      tr("Work (J)")},
                reps, {0.25, 0.25, 0.25, 0.25});
        }
        if (summary.isokinetic.values && !summary.isokinetic.values->repetitions.empty()) {
            // Over each repetition's load range, at the set speed (docs/active-exercises.md).
            heading(tr("Isokinetic load range per repetition"));
            std::vector<QStringList> reps;
            for (const clinical::RecordedIsokineticRepetition& r :
                summary.isokinetic.values->repetitions) {
                reps.push_back({QString::number(r.index + 1), number(r.meanSpeedMmS, 1),
                    number(r.peakN, 1), number(r.peakPathTimeS, 1), number(r.workJ, 2)});
            }
            table({tr("Repetition"), tr("Speed (mm/s)"), tr("Peak (N)"), tr("Peak at (s of path)"),
                      tr("Work (J)")},
                reps, {0.2, 0.2, 0.2, 0.2, 0.2});
        }

        heading(tr("Tracking and control action per actuator"));
        const QStringList actuators{tr("q13"), tr("q23"), tr("q33"), tr("q42")};
        std::vector<QStringList> overall;
        QStringList mae{tr("MAE (mm)")}, sd{tr("std (mm)")}, rv{tr("RV of control (N)")};
        for (std::size_t j = 0; j < 4; ++j) {
            mae << number(summary.maeMm[j], 3);
            sd << number(summary.stdMm[j], 3);
            rv << number(summary.rvN[j], 3);
        }
        overall = {mae, sd, rv};
        table(QStringList{tr("Overall")} + actuators, overall, {0.28, 0.18, 0.18, 0.18, 0.18});

        heading(tr("Tracking MAE per stage (mm)"));
        std::vector<QStringList> stages;
        for (const StageSummary& st : summary.stages) {
            QStringList row{
                tr("%1 (%2-%3 s)").arg(st.stage).arg(number(st.from, 1), number(st.to, 1))};
            for (std::size_t j = 0; j < 4; ++j) {
                row << number(st.maeMm[j], 3);
            }
            stages.push_back(row);
        }
        table(QStringList{tr("Stage")} + actuators, stages, {0.28, 0.18, 0.18, 0.18, 0.18});
    }

    std::vector<QPointF> channel(const std::function<double(const telemetry::Sample&)>& value) const
    {
        std::vector<QPointF> points;
        points.reserve(data_.samples.size());
        for (const telemetry::Sample& s : data_.samples) {
            points.emplace_back(s.t, value(s));
        }
        return points;
    }

    void plots()
    {
        heading(tr("Signals"));
        PlotSpec error{tr("Tracking error e = q - q_ref"), tr("mm"), {}, {}, {}};
        PlotSpec force{tr("Actuator force tau"), tr("N"), {}, {}, {}};
        const QStringList names{tr("q13"), tr("q23"), tr("q33"), tr("q42")};
        for (std::size_t j = 0; j < 4; ++j) {
            error.series.push_back({names[static_cast<int>(j)],
                channel([j](const telemetry::Sample& s) { return 1000.0 * s.e[j]; })});
            force.series.push_back({names[static_cast<int>(j)],
                channel([j](const telemetry::Sample& s) { return s.tau[j]; })});
        }
        drawPlot(error);
        drawPlot(force);
        const bool estimated = !data_.samples.empty() && data_.samples.front().estimatedCount > 0;
        if (estimated) {
            const clinical::LegMassScale& scale = data_.legMassScale;
            PlotSpec mass{
                tr("Estimated leg mass (+- one standard deviation)"), tr("kg"), {}, {}, {}};
            mass.series.push_back({tr("leg mass"), channel([&](const telemetry::Sample& s) {
                                       return scale.kilograms(s.thetaHat[0]);
                                   })});
            for (const telemetry::Sample& s : data_.samples) {
                const double m = scale.kilograms(s.thetaHat[0]);
                const double d = scale.kilogramsSigma(s.sigma[0]);
                // A band wider than the estimate itself says "nothing known yet" (RLS starts from a
                // covariance of thousands of kilograms): left out, or it would scale the axis and
                // flatten the estimate into a line.
                const bool informative = d <= std::max(1.0, std::abs(m));
                const double nan = std::numeric_limits<double>::quiet_NaN();
                mass.bandLower.emplace_back(s.t, informative ? m - d : nan);
                mass.bandUpper.emplace_back(s.t, informative ? m + d : nan);
            }
            drawPlot(mass);
        }
    }

    void drawPlot(const PlotSpec& spec)
    {
        const double plotHeight = mm(62);
        ensure(plotHeight + 2.0 * lineHeight());
        setFont(10, true);
        painter_.drawText(
            QRectF(0, y_, width_, lineHeight()), Qt::AlignLeft | Qt::AlignVCenter, spec.title);
        y_ += lineHeight();
        setFont(7);
        const double left = mm(16);
        const double bottom = mm(8);
        // The unit on a line of its own above the axis: drawn in the title's line it overprinted
        // the title (issue 17).
        const double fh = lineHeight();
        painter_.drawText(QRectF(0, y_, width_, fh), Qt::AlignLeft | Qt::AlignVCenter, spec.unit);
        y_ += fh;
        const QRectF area(left, y_, width_ - left - mm(2), plotHeight - bottom);

        double xMin = std::numeric_limits<double>::infinity(), xMax = -xMin, yMin = xMin,
               yMax = -xMin;
        auto extend = [&](const std::vector<QPointF>& points) {
            for (const QPointF& p : points) {
                if (std::isfinite(p.y())) {
                    xMin = std::min(xMin, p.x());
                    xMax = std::max(xMax, p.x());
                    yMin = std::min(yMin, p.y());
                    yMax = std::max(yMax, p.y());
                }
            }
        };
        for (const PlotSeries& s : spec.series) {
            extend(s.points);
        }
        extend(spec.bandLower);
        extend(spec.bandUpper);
        painter_.setPen(QPen(Qt::black, mm(0.2)));
        painter_.drawRect(area);
        if (!(xMax > xMin)) {
            painter_.drawText(area, Qt::AlignCenter, tr("no samples in this window"));
            y_ += plotHeight + mm(4);
            return;
        }
        if (!(yMax > yMin)) {
            yMin -= 1.0;
            yMax += 1.0;
        }
        const double margin = 0.05 * (yMax - yMin);
        yMin -= margin;
        yMax += margin;
        auto toPage = [&](QPointF p) {
            return QPointF(area.left() + (p.x() - xMin) / (xMax - xMin) * area.width(),
                area.bottom() - (p.y() - yMin) / (yMax - yMin) * area.height());
        };

        // Grid and tick labels.
        const double xs = tickStep(xMax - xMin);
        for (double x = std::ceil(xMin / xs) * xs; x <= xMax + 1e-9 * xs; x += xs) {
            const QPointF p = toPage({x, yMin});
            painter_.setPen(QPen(QColor(220, 220, 220), mm(0.1)));
            painter_.drawLine(QPointF(p.x(), area.top()), QPointF(p.x(), area.bottom()));
            painter_.setPen(Qt::black);
            painter_.drawText(QRectF(p.x() - mm(8), area.bottom(), mm(16), fh), Qt::AlignCenter,
                QString::number(x, 'g', 6));
        }
        const double ys = tickStep(yMax - yMin);
        for (double yv = std::ceil(yMin / ys) * ys; yv <= yMax + 1e-9 * ys; yv += ys) {
            const QPointF p = toPage({xMin, yv});
            painter_.setPen(QPen(QColor(220, 220, 220), mm(0.1)));
            painter_.drawLine(QPointF(area.left(), p.y()), QPointF(area.right(), p.y()));
            painter_.setPen(Qt::black);
            painter_.drawText(QRectF(0, p.y() - fh / 2, left - mm(1), fh),
                Qt::AlignRight | Qt::AlignVCenter,
                QString::number(std::abs(yv) < 1e-12 * ys ? 0.0 : yv, 'g', 5));
        }
        painter_.drawText(QRectF(area.left(), area.bottom() + fh * 0.8, area.width(), fh),
            Qt::AlignRight | Qt::AlignVCenter, tr("t (s)"));

        painter_.save();
        painter_.setClipRect(area);
        // Events as vertical marks.
        for (const clinical::SessionEvent& e : data_.events) {
            if (e.t >= xMin && e.t <= xMax) {
                const QPointF p = toPage({e.t, yMin});
                painter_.setPen(QPen(e.kind == clinical::EventKind::Alarm ? QColor(200, 0, 0)
                                                                          : QColor(150, 150, 150),
                    mm(0.15), Qt::DashLine));
                painter_.drawLine(QPointF(p.x(), area.top()), QPointF(p.x(), area.bottom()));
            }
        }
        const int columns = std::max(1, static_cast<int>(area.width() / mm(0.25)));
        QList<QPointF> drawn;
        if (!spec.bandLower.empty()) {
            QList<QPointF> upper;
            decimateMinMax(spec.bandLower, columns / 2, drawn);
            decimateMinMax(spec.bandUpper, columns / 2, upper);
            QPainterPath band;
            band.moveTo(toPage(upper.front()));
            for (const QPointF& p : upper) {
                band.lineTo(toPage(p));
            }
            for (auto it = drawn.crbegin(); it != drawn.crend(); ++it) {
                band.lineTo(toPage(*it));
            }
            band.closeSubpath();
            painter_.fillPath(band, QColor(0, 114, 178, 60));
        }
        for (std::size_t i = 0; i < spec.series.size(); ++i) {
            decimateMinMax(spec.series[i].points, columns, drawn);
            QPolygonF line;
            line.reserve(drawn.size());
            for (const QPointF& p : drawn) {
                line << toPage(p);
            }
            painter_.setPen(QPen(kSeriesColours[i % 4], mm(0.25)));
            painter_.drawPolyline(line);
        }
        painter_.restore();

        // Legend above the plot, right-aligned.
        double x = area.right();
        for (std::size_t i = spec.series.size(); i-- > 0;) {
            const double w =
                QFontMetricsF(painter_.font(), &writer_).horizontalAdvance(spec.series[i].name) +
                mm(8);
            x -= w;
            const double ly = area.top() - fh / 2;
            painter_.setPen(QPen(kSeriesColours[i % 4], mm(0.6)));
            painter_.drawLine(QPointF(x, ly), QPointF(x + mm(4), ly));
            painter_.setPen(Qt::black);
            painter_.drawText(QRectF(x + mm(5), ly - fh / 2, w - mm(5), fh),
                Qt::AlignLeft | Qt::AlignVCenter, spec.series[i].name);
        }
        painter_.setPen(Qt::black);
        y_ += plotHeight + mm(4);
    }

    void eventsAndNotes()
    {
        heading(tr("Events"));
        std::vector<QStringList> rows;
        std::vector<QStringList> notes;
        for (const clinical::SessionEvent& e : data_.events) {
            QStringList row{number(e.t, 2), EventLabels::kind(e.kind),
                EventLabels::priority(e.priority), QString::fromStdString(e.text),
                QString::fromStdString(e.user)};
            if (e.kind == clinical::EventKind::Annotation) {
                notes.push_back({number(e.t, 2), QString::fromStdString(e.user),
                    QString::fromStdString(e.text)});
            } else {
                rows.push_back(row);
            }
        }
        if (rows.empty()) {
            rows.push_back({tr("-"), tr("none"), QString(), QString(), QString()});
        }
        table({tr("t (s)"), tr("Kind"), tr("Priority"), tr("Event"), tr("By")}, rows,
            {0.1, 0.12, 0.1, 0.53, 0.15});
        heading(tr("Therapist notes"));
        if (notes.empty()) {
            notes.push_back({tr("-"), QString(), tr("no notes")});
        }
        table({tr("t (s)"), tr("By"), tr("Note")}, notes, {0.1, 0.15, 0.75});
    }

    void signature()
    {
        setFont(10);
        ensure(mm(30));
        y_ += mm(14);
        painter_.drawLine(QPointF(0, y_), QPointF(width_ * 0.45, y_));
        painter_.drawLine(QPointF(width_ * 0.55, y_), QPointF(width_, y_));
        painter_.drawText(QRectF(0, y_, width_ * 0.45, lineHeight()),
            Qt::AlignLeft | Qt::AlignVCenter,
            tr("Therapist: %1").arg(QString::fromStdString(data_.session.therapist)));
        painter_.drawText(QRectF(width_ * 0.55, y_, width_ * 0.45, lineHeight()),
            Qt::AlignLeft | Qt::AlignVCenter, tr("Date"));
        y_ += lineHeight();
        if (!data_.generatedBy.isEmpty()) {
            setFont(8);
            painter_.drawText(QRectF(0, y_, width_, lineHeight()), Qt::AlignLeft | Qt::AlignVCenter,
                tr("Exported by %1").arg(data_.generatedBy));
        }
    }

    QPdfWriter& writer_;
    const SessionReportData& data_;
    int totalPages_;
    QPainter painter_;
    double width_ = 0.0;
    double height_ = 0.0;
    double y_ = 0.0;
    int page_ = 1;
    QString generatedAt_ = QDateTime::currentDateTime().toString(Qt::ISODate);
};

void configure(QPdfWriter& writer, const SessionReportData& data)
{
    writer.setResolution(kResolution);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setPageMargins(
        QMarginsF(kMarginMm, kMarginMm, kMarginMm, kMarginMm), QPageLayout::Millimeter);
    writer.setTitle(SessionReport::tr("Session %1 report").arg(data.session.id));
    writer.setCreator(QStringLiteral("Genu"));
}

} // namespace

QString SessionReport::defaultClinicName() { return tr("Knee rehabilitation clinic"); }

int SessionReport::write(const SessionReportData& input, const QString& path)
{
    SessionReportData data = input;
    if (data.clinicName.isEmpty()) {
        data.clinicName = defaultClinicName();
    }
    // First pass in memory: how many pages, for "n of N".
    int pages = 0;
    {
        QBuffer buffer;
        buffer.open(QIODevice::WriteOnly);
        QPdfWriter counting(&buffer);
        configure(counting, data);
        pages = Renderer(counting, data, 0).render();
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        throw std::runtime_error(path.toStdString() + ": cannot write the report (" +
            file.errorString().toStdString() + ")");
    }
    {
        QPdfWriter writer(&file);
        configure(writer, data);
        Renderer(writer, data, pages).render();
    }
    if (!file.commit()) {
        throw std::runtime_error(path.toStdString() + ": could not write the report (" +
            file.errorString().toStdString() + ")");
    }
    return pages;
}

} // namespace genu::ui
