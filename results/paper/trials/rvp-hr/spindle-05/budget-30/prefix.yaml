budget_s: 30
views: 2
