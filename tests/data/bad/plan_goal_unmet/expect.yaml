# a plan that does not reach the goal: the plan file and the unmet goal
command: [graph, sf3, --plan, plan.txt]
error: PlanError
message: "invalid plan: goal not reached: (machine_is_maintained m3)"
file: plan.txt
