hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = 'steep'}
