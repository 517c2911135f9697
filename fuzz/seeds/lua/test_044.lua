return fig4:height(3) .. ' ' .. fig4:height(-1) .. ' ' .. fig4:height(7)
