# a malformed plan line: the plan file and its line number
command: [plan, sf3, --plan, plan.txt]
error: PlanError
message: "malformed plan line"
file: plan.txt
line: 3
