name: c
app: cloth
