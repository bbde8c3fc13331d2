# a plan with a failing happening: the plan file, the line and the happening
command: [plan, af3, --plan, plan.txt]
error: PlanError
message: "start (maintain_machine m2): condition (robot_at m2) does not hold"
file: plan.txt
line: 3
