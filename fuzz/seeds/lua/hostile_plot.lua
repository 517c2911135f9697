local tr = hop.trace{columns = {"t", "y'.system('touch pwn').'"}, data = {t = {0, 1}, ["y'.system('touch pwn').'"] = {1, 2}}}
print(pcall(hop.plot, {trace = tr, y = "y'.system('touch pwn').'", title = "`touch pwn`\n@x", out = "|touch pwn/a.png"}))
