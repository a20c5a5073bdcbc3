budget_s: 60
views: 4
