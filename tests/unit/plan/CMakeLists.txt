tetfront_add_test(plan arrange.cpp discretize.cpp mesh_plan_cases.cpp mesh_plan_hard.cpp validate_plan.cpp narrow_passages.cpp)
