# Agent/task suitability s_ij (thesis Table A.9): robot type -> {task type: value in [0, 1]}.
# A robot may take a task when s_ij >= min_suitability (default 0.65, Table A.1).
alpha:   {A1: 0.0, A2: 1.0, B: 1.0, C: 1.0, D: 0.0,  E: 0.0,  F: 0.0}
delta:   {A1: 0.0, A2: 1.0, B: 0.5, C: 0.9, D: 0.0,  E: 0.0,  F: 0.0}
rho:     {A1: 0.0, A2: 1.0, B: 0.9, C: 0.5, D: 0.0,  E: 0.0,  F: 0.0}
beta:    {A1: 1.7, A2: 0.0, B: 0.0, C: 0.0, D: 0.90, E: 0.70, F: 0.50}
epsilon: {A1: 1.0, A2: 0.0, B: 0.0, C: 0.0, D: 0.70, E: 0.50, F: 0.90}
tau:     {A1: 1.0, A2: 0.0, B: 0.0, C: 0.0, D: 0.50, E: 0.90, F: 0.70}
