// placeholder so the library has a source; removed once real sources exist
