local t = hop.trace{columns = {'t', 'y'}} t:push{t = 0, y = 1} t:push{1, 2} return #t .. ' ' .. t:column('y')[2] .. ' ' .. t:row(-1).t
