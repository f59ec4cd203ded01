// Plans around one block with CTopPRM through SimpleSetup; exits 0 when both
// ways around it are found.
#include <ctopprm/CTopPRM.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include <iostream>

int main()
{
    namespace ob = ompl::base;
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 10.0);
    ompl::geometric::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ob::State *s) {
        const auto *v = s->as<ob::RealVectorStateSpace::StateType>();
        return !(v->values[0] > 4 && v->values[0] < 6 && v->values[1] > 3 && v->values[1] < 7);
    });
    ob::ScopedState<> start(space), goal(space);
    start[0] = 1;
    start[1] = 5;
    goal[0] = 9;
    goal[1] = 5;
    ss.setStartAndGoalStates(start, goal);
    auto planner = std::make_shared<ctopprm::CTopPRM>(ss.getSpaceInformation());
    planner->params().setParam("seed", "1");
    ss.setPlanner(planner);
    if (ss.solve(5.0) != ob::PlannerStatus::EXACT_SOLUTION)
        return 1;
    const auto count = ss.getProblemDefinition()->getSolutionCount();
    std::cout << count << " distinct paths\n";
    return count == 2 ? 0 : 1;
}
