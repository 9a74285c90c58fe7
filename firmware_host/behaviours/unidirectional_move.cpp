// unidirectional_move.cpp: short of the target on the arriving side, then the target.
#include "unidirectional_move.hpp"

namespace amb::host {

Status move_unidirectionally(Robot &robot, const UnidirectionalMove &move, const std::vector<JointRange> &limits,
                             const std::vector<double> &max_speeds_rad_s, double settle_timeout_s) {
    if (move.targets.size() != limits.size() || move.joints.size() != move.directions.size() || !(move.take_up_rad >= 0))
        return Status::error(Status::Code::invalid_argument,
                             "unidirectional move: a target per joint, a direction per listed joint and take_up_rad >= 0");
    for (std::size_t j = 0; j < move.targets.size(); ++j)
        if (!limits[j].contains(move.targets[j]))
            return Status::error(Status::Code::out_of_limits, "unidirectional move: the target of " + robot.joint_name(j) +
                                                                  " leaves its limits");
    std::vector<double> short_of = move.targets;
    bool any = false;
    for (std::size_t i = 0; i < move.joints.size(); ++i) {
        const std::size_t j = move.joints[i];
        if (j >= move.targets.size())
            return Status::error(Status::Code::invalid_argument, "unidirectional move: joint index out of range");
        const double before = move.targets[j] - move.directions[i] * move.take_up_rad;
        if (move.take_up_rad > 0 && limits[j].contains(before)) short_of[j] = before, any = true;
    }
    if (any) {
        if (Status s = robot.command_positions(short_of.data(), max_speeds_rad_s.data()); !s) return s;
        if (Status s = robot.wait_until_settled(settle_timeout_s); !s) return s;
    }
    if (Status s = robot.command_positions(move.targets.data(), max_speeds_rad_s.data()); !s) return s;
    return robot.wait_until_settled(settle_timeout_s);
}

}  // namespace amb::host
