# a plan naming an unknown action: the plan file, the line
command: [plan, sf3, --plan, plan.txt]
error: PlanError
message: "unknown action (fly_to_machine m2)"
file: plan.txt
line: 4
