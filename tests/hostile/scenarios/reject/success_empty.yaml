name: c
app: cloth
success: []
