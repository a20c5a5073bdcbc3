budget_s: 120
views: 8
