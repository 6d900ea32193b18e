#pragma once
// Independent checks of a report page: python3's html.parser for structure and
// self-containment, and a tiny extractor of headline values from markup.
#include <fstream>
#include <sstream>
#include <string>

#include "sample_report.h"

namespace hexsweep::test {

inline std::string python3() {
  for (const char* py : {"/usr/bin/python3", "python3"})
    if (std::system((std::string(py) + " -c 'import html.parser' > /dev/null 2>&1").c_str()) == 0) return py;
  return "";
}

// Prints "ok <elements> <svgs>" or "error ..." for the page at `path`:
// balanced non-void elements, no external resource (src/href to a URL,
// <link>, <script src>, CSS url()/@import), embedded JSON parses.
inline std::string python_html_check(const std::string& path) {
  const std::string script = R"PY(
import sys, json, re
from html.parser import HTMLParser
VOID = {'area','base','br','col','embed','hr','img','input','link','meta','source','track','wbr'}
class P(HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.stack=[]; self.errors=[]; self.count=0; self.svgs=0; self.in_data=False; self.data=''; self.in_style=False; self.style=''
    def handle_starttag(self, tag, attrs):
        self.count+=1
        if tag=='svg': self.svgs+=1
        a=dict(attrs)
        for k in ('src','href','xlink:href'):
            if k in a and not (a[k] or '').startswith(('#','data:')): self.errors.append('external %s=%s' % (k, a[k]))
        if tag=='link': self.errors.append('link element')
        if tag=='script' and 'src' in a: self.errors.append('script src')
        if tag=='script' and a.get('id')=='report-data': self.in_data=True
        if tag=='style': self.in_style=True
        if tag not in VOID: self.stack.append((tag, self.getpos()))
    def handle_startendtag(self, tag, attrs):
        self.count+=1
    def handle_endtag(self, tag):
        if tag in VOID: return
        if not self.stack or self.stack[-1][0]!=tag:
            self.errors.append('unexpected </%s> at %s (open: %s)' % (tag, self.getpos(), self.stack[-1] if self.stack else None)); return
        self.stack.pop()
        if tag=='script': self.in_data=False
        if tag=='style': self.in_style=False
    def handle_data(self, d):
        if self.in_data: self.data+=d
        if self.in_style: self.style+=d
p=P()
text=open(sys.argv[1], encoding='utf-8').read()
p.feed(text); p.close()
if not text.startswith('<!DOCTYPE html>'): p.errors.append('no doctype')
if p.stack: p.errors.append('unclosed %s' % p.stack)
if re.search(r'url\(|@import', p.style): p.errors.append('external css')
try: json.loads(p.data)
except Exception as e: p.errors.append('embedded json: %s' % e)
print('error ' + '; '.join(p.errors) if p.errors else 'ok %d %d' % (p.count, p.svgs))
)PY";
  const std::string file = path + ".check.py";
  std::ofstream(file) << script;
  return run_capture(python3() + " " + file + " '" + path + "' 2>&1");
}

// Text content of the element with the given id attribute (first match; tags inside stripped).
inline std::string element_text(const std::string& page, const std::string& id) {
  const size_t at = page.find("id=\"" + id + "\"");
  if (at == std::string::npos) return "<missing>";
  const size_t open = page.find('>', at);
  const size_t close = page.find("</", open);
  std::string s = page.substr(open + 1, close - open - 1);
  return s;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace hexsweep::test
