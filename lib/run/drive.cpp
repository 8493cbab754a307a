#include "run/drive.hpp"

#include "errors/errors.hpp"
#include "run/clock.hpp"
#include "stream/pixels.hpp"

#include <algorithm>
#include <optional>

namespace slamfuse::run {

namespace {

/// The estimate sensor's description: after every sensor of the input, so its id is the next free one.
stream::SensorInfo estimate_sensor(const stream::Reader& input, const std::string& algorithm,
                                   const std::map<std::string, std::string>& params) {
    stream::SensorInfo s;
    s.id = 0;
    for (const auto& [id, sensor] : input.sensors())
        s.id = std::max<std::uint16_t>(s.id, id + 1);
    s.kind = stream::SensorKind::Estimate;
    s.name = "estimate";
    s.algorithm = algorithm;
    s.reference = "body";
    for (const auto& [key, value] : params)
        s.extra["param." + key] = value;
    return s;
}

class Driver {
  public:
    Driver(stream::Reader& input, stream::StageOutput& output, const RunnerFactory& make,
           const DriveConfig& config)
        : input_(input), output_(output), make_(make), config_(config) {
        try {
            runner_ = make(input_.info());
            algorithm_ = runner_->name();
        } catch (const std::exception& e) {
            start_failure_ =
                stream::Event{stream::EventKind::Error, std::string("did not start: ") + e.what()};
            summary_.start_failure = start_failure_->message;
            summary_.start_code = exit_code_of(e);
            if (const auto* f = dynamic_cast<const AlgorithmFailure*>(&e)) start_failure_->kind = f->kind();
        }
    }

    DriveSummary run() {
        while (const stream::Record* r = input_.next()) {
            output_.forward(*r);
            if (stream::is_sensor_data(r->header.type)) offer(*r);
            if (config_.on_record) config_.on_record(*r);
        }
        flush_timing();
        if (start_failure_) output_.writer().write({estimate_id(), stream::kNoFrame, 0}, *start_failure_);
        if (runner_) {
            try {
                if (!begun_) begin(); // no record of a consumed kind came: a required sensor is missing
                for (const algorithm::FinalPose& p : runner_->finish()) {
                    write_pose({estimate_id(), p.frame_id, p.stamp_ns}, p.pose, stream::kPoseFinal);
                    ++summary_.final_poses;
                }
            } catch (const AlgorithmFailure& e) {
                record_failure(e, {estimate_id(), stream::kNoFrame, 0});
            }
        }
        estimate_id();
        output_.finish();
        return summary_;
    }

  private:
    /// The exit code a start failure calls for: the failure's own, 4 for the algorithm's.
    static int exit_code_of(const std::exception& e) {
        if (dynamic_cast<const AlgorithmFailure*>(&e)) return kAlgorithmFailed;
        if (dynamic_cast<const UsageError*>(&e)) return kUsage;
        if (const auto* f = dynamic_cast<const Failure*>(&e)) return f->code();
        return kFailure;
    }

    void offer(const stream::Record& r) {
        const std::uint64_t frame = r.header.frame_id;
        if (frame < config_.from_frame) return;
        const stream::RecordMeta meta{estimate_id(), frame, r.header.stamp_ns};
        if (!runner_) {
            if (!restart_pending_ || frame == failed_frame_) return;
            restart(meta);
            if (!runner_) return;
        }
        if (!runner_->consumes(input_.sensor(r.header.sensor_id).kind)) return;
        if (frame != fed_frame_) {
            if (summary_.frames >= config_.max_frames) return;
            flush_timing();
            fed_frame_ = frame;
            ++summary_.frames;
        }
        try {
            if (!begun_) begin();
            const Step step = runner_->process(raw_(r)); // decoded here, outside the algorithm's clock
            if (step.output.pose) {
                write_pose(meta, *step.output.pose, 0);
                ++summary_.poses;
            }
            for (const stream::Event& event : step.output.events)
                output_.writer().write(meta, event);
            if (!timing_) timing_ = stream::Timing{};
            accumulate(*timing_, step.timing);
            timing_meta_ = meta;
        } catch (const AlgorithmFailure& e) {
            flush_timing();
            record_failure(e, meta);
        }
    }

    /// The algorithm's initialisation, with the stream's sensors of the kinds it consumes.
    void begin() {
        std::map<std::uint16_t, stream::SensorInfo> sensors;
        for (const auto& [id, sensor] : input_.sensors())
            if (runner_->consumes(sensor.kind)) sensors.emplace(id, sensor);
        begun_ = true;
        runner_->begin(sensors);
    }

    void restart(const stream::RecordMeta& meta) {
        restart_pending_ = false;
        try {
            runner_ = make_(input_.info());
            begun_ = false;
            ++summary_.restarts;
            output_.writer().write(meta,
                                   stream::Event{stream::EventKind::Restarted,
                                                 "restarted at frame " + std::to_string(meta.frame_id)});
        } catch (const std::exception& e) {
            output_.writer().write(
                meta, stream::Event{stream::EventKind::Error, std::string("restart failed: ") + e.what()});
        }
    }

    void record_failure(const AlgorithmFailure& e, const stream::RecordMeta& meta) {
        const std::string where =
            meta.frame_id == stream::kNoFrame ? "at the end" : "frame " + std::to_string(meta.frame_id);
        const std::string message = where + ": " + e.what();
        output_.writer().write(meta, stream::Event{e.kind(), message});
        if (summary_.failures++ == 0) summary_.first_failure = message;
        runner_.reset();
        restart_pending_ = config_.restart_on_failure;
        failed_frame_ = meta.frame_id;
    }

    void write_pose(const stream::RecordMeta& meta, const stream::Pose& pose, std::uint32_t flags) {
        output_.writer().write(stream::RecordType::EstimatedPose, meta,
                               stream::encode(stream::PoseRecord{pose, flags}));
    }

    void flush_timing() {
        if (timing_) output_.writer().write(timing_meta_, *timing_);
        timing_.reset();
    }

    /// The estimate sensor's id; its description goes out on first use.
    std::uint16_t estimate_id() {
        if (!estimate_) {
            estimate_ = estimate_sensor(input_, algorithm_, config_.params);
            output_.writer().write(*estimate_);
        }
        return estimate_->id;
    }

    stream::Reader& input_;
    stream::StageOutput& output_;
    const RunnerFactory& make_;
    const DriveConfig& config_;
    std::unique_ptr<Runner> runner_;
    std::string algorithm_;
    std::optional<stream::Event> start_failure_;
    std::optional<stream::SensorInfo> estimate_;
    bool begun_ = false;
    bool restart_pending_ = false;
    std::uint64_t failed_frame_ = stream::kNoFrame;
    std::uint64_t fed_frame_ = stream::kNoFrame;
    std::optional<stream::Timing> timing_;
    stream::RecordMeta timing_meta_;
    stream::RawRecords raw_; // algorithms (and adapters) are handed raw pixels only
    DriveSummary summary_;
};

} // namespace

DriveSummary drive(stream::Reader& input, stream::StageOutput& output, const RunnerFactory& make,
                   const DriveConfig& config) {
    return Driver(input, output, make, config).run();
}

} // namespace slamfuse::run
