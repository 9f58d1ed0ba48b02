#pragma once
// The help panel: the method in a few paragraphs with its equations, what each plot
// shows, and a glossary of the symbols (resources/help.html); the table of recorded
// channels is generated from core/channels.h so it never disagrees with the CSV.

#include <QTextBrowser>

namespace fpi::ui {

class HelpPanel : public QTextBrowser {
  Q_OBJECT
 public:
  explicit HelpPanel(QWidget* parent = nullptr);
  static QString html();  // the whole page
};

}  // namespace fpi::ui
